// Query understanding: a request resolved to a label; the PLSA's view of it for the policies.
#include "planning/request.h"

#include <algorithm>
#include <sstream>

namespace seekbench::planning {

std::vector<std::optional<double>> ResolveRequest(AgentContext& ctx,
                                                  const perception::WordVectors* words,
                                                  const std::string& request, double t) {
  Knowledge& k = ctx.k;
  Request& req = k.request;
  req.text = request;
  req.parsed = perception::ParseQuery(request);
  req.vector = words ? perception::QueryVector(req.parsed, *words) : perception::Embedding{};
  const perception::ParsedQuery& parsed = req.parsed;
  const perception::Embedding& vector = req.vector;
  const auto& labels = ctx.recognizer.labels();
  auto known = [&](const std::string& l) {
    return std::find(labels.begin(), labels.end(), l) != labels.end();
  };
  // The per-table similarity when asked (for the record and the policies).
  std::vector<std::optional<double>> ss;
  for (int i = 0; i < k.memory.containers(); ++i) ss.push_back(k.memory.Similarity(vector, i));

  std::string label, how;
  std::string joined;  // the positive words as a label: "cereal box" -> cereal_box
  for (const auto& w : parsed.positive) joined += (joined.empty() ? "" : "_") + w;
  if (known(request)) {
    label = request, how = "a label";
  } else if (known(joined)) {
    label = joined, how = "names a label";
  } else if (!vector.empty()) {
    double best = -2;
    for (const auto& l : labels) {
      if (l == perception::kUnknownLabel) continue;
      // A label with a negated word is what the request excludes.
      const auto words = perception::SplitWords(l);
      if (perception::DirectMatch(perception::ParsedQuery{"", {}, parsed.negative, {}}, words) < 0)
        continue;
      const auto s = perception::Similarity(vector, k.memory.LabelVector(l));
      if (s && *s > best) best = *s, label = l;
    }
    std::ostringstream os;
    os.precision(3);
    os << "most similar label, " << best;
    how = os.str();
    if (best < ctx.params.min_label_similarity) label.clear();
  }
  std::ostringstream detail;
  detail << request;
  if (label.empty()) {
    label = request;
    detail << " (not a label the robot knows"
           << (parsed.empty()   ? "; an empty request"
               : !words         ? ""
               : vector.empty() ? "; no known word"
                                : "; none similar enough")
           << ")";
  } else if (label != request) {
    detail << " -> " << label << " (" << how << ")";
  }
  if (!vector.unknown.empty()) {
    detail << "; out of vocabulary:";
    for (const auto& w : vector.unknown) detail << " " << w;
  }
  ctx.Log(t, EventType::kQuery, -1, detail.str());
  if (std::any_of(ss.begin(), ss.end(), [](const auto& s) { return s; })) {
    std::ostringstream text;
    text.precision(3);
    text << "SS";
    for (int i = 0; i < k.memory.containers(); ++i) {
      text << " " << k.map.tables[i].name << " ";
      if (ss[i])
        text << *ss[i];
      else
        text << "-";
    }
    ctx.Log(t, EventType::kSemantics, -1, text.str());
  }
  req.label = label;
  return ss;
}

void AddSemantics(const Knowledge& k, const perception::WordVectors* words, SearchContext* ctx) {
  const Request& r = k.request;
  ctx->empty_request = r.parsed.empty();
  ctx->no_similarity = !words             ? "no semantic model"
                       : r.parsed.empty() ? "empty request"
                       : r.vector.empty() ? "no known word in '" + r.text + "'"
                                          : "";
  ctx->similarity = [&k](int i) { return k.memory.Similarity(k.request.vector, i); };
  ctx->direct_match = [&k](int i) { return k.memory.DirectMatchScore(k.request.parsed, i); };
}

}  // namespace seekbench::planning
