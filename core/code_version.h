#pragma once
/// The version of the code a binary was built from, stamped at build time
/// (cmake/CodeVersion.cmake); the target seekbench::code_version defines these.

namespace seekbench {

/// 12 hex digits: the git tree hash of the source as built, without baselines/, docs/ and
/// Markdown files (they cannot change a result). Equal versions are equal code, committed or
/// not. "unknown" outside a git checkout. Stamped into every result row, model and baseline.
const char* CodeVersion();

/// The commit the source was built at (`git describe`), "-dirty" when the source differed
/// from it; for people (`seekbench --version`), not for comparing results.
const char* CodeCommit();

}  // namespace seekbench
