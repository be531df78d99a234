#include "planning/privileged.h"

#include <algorithm>
#include <stdexcept>

namespace seekbench::planning {

const EnumNames<Privilege>& PrivilegeNames() {
  static const EnumNames<Privilege> names{{"target_table", Privilege::kTargetTable},
                                          {"perception", Privilege::kPerception},
                                          {"localization", Privilege::kLocalization},
                                          {"grasp", Privilege::kGrasp}};
  return names;
}

bool PrivilegeSet::Has(Privilege p) const { return std::find(on.begin(), on.end(), p) != on.end(); }

std::string PrivilegeSet::Text() const {
  std::string text;
  for (const auto& [name, p] : PrivilegeNames()) {
    if (Has(p)) text += (text.empty() ? "" : ",") + std::string(name);
  }
  return text;
}

Pose2 Privileged::TruePose() const {
  throw std::logic_error("the true pose was not granted (privileges: [localization])");
}

std::vector<TrueObject> Privileged::ObjectsInView(const RgbdFrame&,
                                                  const perception::TableRegion&) const {
  throw std::logic_error("true perception was not granted (privileges: [perception])");
}

bool Privileged::AttachToGripper() {
  throw std::logic_error("the magic grasp was not granted (privileges: [grasp])");
}

void Privileged::ReleaseFromGripper() {
  throw std::logic_error("the magic grasp was not granted (privileges: [grasp])");
}

}  // namespace seekbench::planning
