#pragma once
/// Query understanding (thesis ch. 5): a request in plain English is resolved to the label it
/// names, or else the most similar one; the search policies get the PLSA's similarity of the
/// request to every table.

#include <optional>
#include <string>
#include <vector>

#include "perception/word_vectors.h"
#include "planning/behaviour.h"
#include "planning/search_policy.h"

namespace seekbench::planning {

/// Parses `request` and writes it, and the label it resolves to, into the knowledge (logged as
/// `query`, with the similarities as `semantics`). `words`: the semantic model, or null (then a
/// request must name a label). Returns the PLSA's similarity of the request to each table
/// (nullopt: no picture of the table, or no known word).
std::vector<std::optional<double>> ResolveRequest(AgentContext& ctx,
                                                  const perception::WordVectors* words,
                                                  const std::string& request, double t);

/// The semantic memory's view of the current request, for the policy.
void AddSemantics(const Knowledge& k, const perception::WordVectors* words, SearchContext* sc);

}  // namespace seekbench::planning
