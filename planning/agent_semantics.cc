// The agent's PLSA (thesis ch. 4) and query understanding (ch. 5): pictures of tables teach
// the semantic memory, passively while wandering and, with keep_learning, during queries; a
// request in plain English is resolved to the label it names; policies get the semantic
// similarity of the request to every table.

#include <algorithm>
#include <limits>
#include <sstream>

#include "planning/agent.h"

namespace seekbench::planning {

void Agent::SetWordVectors(std::shared_ptr<const perception::WordVectors> words) {
  words_ = std::move(words);
  perception::SemanticMemory memory(words_.get(), memory_.containers(), p_.semantic_buffer_images);
  for (int k = 0; k < memory_.containers(); ++k) {
    for (const auto& image : memory_.Images(k)) memory.Add(k, image);
  }
  memory_ = std::move(memory);
}

void Agent::StartPassiveLearning(double seconds, double stamp_s) {
  state_ = QueryState::kLearning;
  learn_until_s_ = stamp_s + seconds;
  phase_ = Phase::kChoose;
  goal_ = Goal::kView;
  unvisited_.clear();
  for (int i = 0; i < static_cast<int>(map_.tables.size()); ++i) unvisited_.push_back(i);
  current_ = -1;
  wander_table_ = -1;
  glimpse_pending_ = false;
  follower_.Stop();
  last_stamp_s_ = stamp_s;
  std::ostringstream detail;
  detail << "wandering " << seconds << " s; buffer " << p_.semantic_buffer_images << " pictures";
  Log(stamp_s, "passive_learning", -1, detail.str());
}

bool Agent::ChooseWander(const Pose2& pose, double t) {
  const int n = static_cast<int>(map_.tables.size());
  // Each try either drives or rules a table out, so n tries settle it.
  std::vector<int> candidates;
  for (int k = 0; k < n; ++k) {
    if (k != wander_table_ || n == 1) candidates.push_back(k);
  }
  while (!candidates.empty()) {
    const int pick = wander_rng_.UniformInt(0, static_cast<int>(candidates.size()) - 1);
    current_ = candidates[pick];
    candidates.erase(candidates.begin() + pick);
    view_ = static_cast<std::size_t>(
        wander_rng_.UniformInt(0, static_cast<int>(views_[current_].size()) - 1));
    if (DriveToView(pose, t)) {
      wander_table_ = current_;
      return true;
    }
  }
  // Nowhere to go: the phase ends here.
  follower_.Stop();
  learn_until_s_ = t;
  Log(t, "passive_done", -1, "no table reachable");
  state_ = QueryState::kIdle;
  return false;
}

void Agent::Learn(int table, const perception::Inspection& view, double t) {
  if (state_ == QueryState::kSearching && !p_.keep_learning) return;
  // Cognitive attention: the table in view (most of its contour, close enough), at most one
  // picture per table every learn_period_s.
  if (!view.attention.in_view || t - last_learn_s_[table] < p_.learn_period_s - 1e-9) return;
  last_learn_s_[table] = t;
  perception::LabelledImage image;
  image.stamp_s = t;
  for (const auto& r : view.recognitions) {
    if (r.label == perception::kUnknownLabel || r.top_k.empty()) continue;
    image.objects.push_back(r.top_k);
  }
  memory_.Add(table, image);
  learned_.emplace_back(table, std::move(image));
}

std::string Agent::ResolveRequest(const std::string& request, double t) {
  request_ = request;
  parsed_ = perception::ParseQuery(request);
  request_vector_ = words_ ? perception::QueryVector(parsed_, *words_) : perception::Embedding{};
  const auto& labels = recognizer_.labels();
  auto known = [&](const std::string& l) {
    return std::find(labels.begin(), labels.end(), l) != labels.end();
  };
  // The per-table similarity when asked (for the record and the policies).
  request_ss_.clear();
  for (int k = 0; k < memory_.containers(); ++k)
    request_ss_.push_back(memory_.Similarity(request_vector_, k));

  std::string label, how;
  std::string joined;  // the positive words as a label: "cereal box" -> cereal_box
  for (const auto& w : parsed_.positive) joined += (joined.empty() ? "" : "_") + w;
  if (known(request)) {
    label = request, how = "a label";
  } else if (known(joined)) {
    label = joined, how = "names a label";
  } else if (!request_vector_.empty()) {
    double best = -2;
    for (const auto& l : labels) {
      if (l == perception::kUnknownLabel) continue;
      // A label with a negated word is what the request excludes.
      const auto words = perception::SplitWords(l);
      if (perception::DirectMatch(perception::ParsedQuery{"", {}, parsed_.negative, {}}, words) < 0)
        continue;
      const auto s = perception::Similarity(request_vector_, memory_.LabelVector(l));
      if (s && *s > best) best = *s, label = l;
    }
    std::ostringstream os;
    os.precision(3);
    os << "most similar label, " << best;
    how = os.str();
    if (best < p_.min_label_similarity) label.clear();
  }
  std::ostringstream detail;
  detail << request;
  if (label.empty()) {
    label = request;
    detail << " (not a label the robot knows"
           << (parsed_.empty()           ? "; an empty request"
               : !words_                 ? ""
               : request_vector_.empty() ? "; no known word"
                                         : "; none similar enough")
           << ")";
  } else if (label != request) {
    detail << " -> " << label << " (" << how << ")";
  }
  if (!request_vector_.unknown.empty()) {
    detail << "; out of vocabulary:";
    for (const auto& w : request_vector_.unknown) detail << " " << w;
  }
  Log(t, "query", -1, detail.str());
  if (std::any_of(request_ss_.begin(), request_ss_.end(), [](const auto& s) { return s; })) {
    std::ostringstream ss;
    ss.precision(3);
    ss << "SS";
    for (int k = 0; k < memory_.containers(); ++k) {
      ss << " " << map_.tables[k].name << " ";
      if (request_ss_[k])
        ss << *request_ss_[k];
      else
        ss << "-";
    }
    Log(t, "semantics", -1, ss.str());
  }
  return label;
}

void Agent::AddSemantics(SearchContext* ctx) const {
  ctx->empty_request = parsed_.empty();
  ctx->no_similarity = !words_                   ? "no semantic model"
                       : parsed_.empty()         ? "empty request"
                       : request_vector_.empty() ? "no known word in '" + request_ + "'"
                                                 : "";
  ctx->similarity = [this](int k) { return memory_.Similarity(request_vector_, k); };
  ctx->direct_match = [this](int k) { return memory_.DirectMatchScore(parsed_, k); };
}

}  // namespace seekbench::planning
