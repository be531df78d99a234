#include "perception/verification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "perception/calibration.h"

namespace seekbench::perception {
namespace {

constexpr double kLogFloor = -700.0;  // log of a posterior that underflowed

double LogSumExp(const std::vector<double>& v) {
  const double m = *std::max_element(v.begin(), v.end());
  double s = 0;
  for (double x : v) s += std::exp(x - m);
  return m + std::log(s);
}

}  // namespace

std::vector<ClusterEvidence> EvidenceOf(const std::vector<Eigen::Vector3d>& centroids_W,
                                        const std::vector<Recognition>& recognitions,
                                        const Recognizer& recognizer) {
  if (centroids_W.size() != recognitions.size())
    throw std::invalid_argument("EvidenceOf: one centroid per recognition");
  const std::size_t labels = recognizer.labels().size();
  std::vector<ClusterEvidence> out(recognitions.size());
  for (std::size_t i = 0; i < recognitions.size(); ++i) {
    out[i].centroid_W = centroids_W[i];
    const Recognition& r = recognitions[i];
    if (r.geometry_score.empty() && r.appearance_score.empty()) {
      // No cue scores (a recognition from elsewhere, e.g. privileged): its top-k as they are,
      // the rest of the mass spread over the other labels.
      if (r.top_k.empty() || labels == 0) continue;
      std::vector<double> p(labels, -1.0);
      double mass = 0;
      for (const auto& [label, posterior] : r.top_k) {
        const int l = recognizer.LabelIndex(label);
        if (l < 0) continue;
        p[l] = posterior;
        mass += posterior;
      }
      const auto rest = std::count(p.begin(), p.end(), -1.0);
      for (double& x : p)
        if (x < 0) x = rest > 0 ? std::max(0.0, 1.0 - mass) / rest : 0.0;
      out[i].posterior = std::move(p);
      continue;
    }
    out[i].posterior =
        CalibratedPosterior(r.geometry_score, r.appearance_score, recognizer.calibration());
    if (out[i].posterior.size() != labels)
      throw std::logic_error("EvidenceOf: a posterior over other labels than the recognizer's");
  }
  return out;
}

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kFound:
      return "found";
    case Verdict::kAbsent:
      return "absent";
    case Verdict::kUndecided:
      return "undecided";
  }
  return "?";
}

TableEvidence::TableEvidence(int labels, double associate_m)
    : labels_(labels), associate_m_(associate_m) {}

std::vector<int> TableEvidence::AddView(const std::vector<ClusterEvidence>& clusters, bool close) {
  ++views_;
  // Pairs within reach whose labels do not argue for two objects, nearest first; each cluster
  // and each existing track taken once.
  std::vector<std::tuple<double, int, int>> pairs;  // (distance, cluster, track)
  const int old_tracks = static_cast<int>(tracks_.size());
  std::vector<std::vector<double>> track_p(old_tracks);  // each scored track's posterior
  for (int t = 0; t < old_tracks; ++t) {
    const std::vector<double>& log_p = tracks_[t].log_posterior;
    if (log_p.empty()) continue;
    const double z = LogSumExp(log_p);
    for (double x : log_p) track_p[t].push_back(std::exp(x - z));
  }
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
    for (int t = 0; t < old_tracks; ++t) {
      const double d = (clusters[c].centroid_W - tracks_[t].centroid_W).norm();
      if (d > associate_m_) continue;
      const std::vector<double>& q = clusters[c].posterior;
      if (!q.empty() && q.size() == track_p[t].size()) {
        double same = 0;
        for (int l = 0; l < labels_; ++l) same += track_p[t][l] * q[l];
        if (labels_ * same < 1.0) continue;
      }
      pairs.emplace_back(d, c, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> track_of(clusters.size(), -1);
  std::vector<bool> taken(old_tracks, false);
  for (const auto& [d, c, t] : pairs) {
    if (track_of[c] >= 0 || taken[t]) continue;
    track_of[c] = t;
    taken[t] = true;
  }
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
    if (track_of[c] < 0) {
      track_of[c] = static_cast<int>(tracks_.size());
      tracks_.emplace_back();
    }
    Track& t = tracks_[track_of[c]];
    const ClusterEvidence& e = clusters[c];
    t.centroid_W = e.centroid_W;
    ++t.views;
    t.close_views += close;
    if (e.posterior.empty()) continue;
    if (static_cast<int>(e.posterior.size()) != labels_)
      throw std::invalid_argument("TableEvidence: a posterior over another number of labels");
    if (t.log_posterior.empty()) t.log_posterior.assign(labels_, 0.0);
    for (int l = 0; l < labels_; ++l)
      t.log_posterior[l] += e.posterior[l] > 0 ? std::log(e.posterior[l]) : kLogFloor;
  }
  return track_of;
}

double TableEvidence::TargetProbability(int track, int target) const {
  const Track& t = tracks_.at(track);
  if (t.log_posterior.empty() || target < 0 || target >= labels_) return 0.0;
  return std::exp(t.log_posterior[target] - LogSumExp(t.log_posterior));
}

int TableEvidence::BestTrack(int target) const {
  int best = -1;
  double best_p = -1;
  for (int i = 0; i < static_cast<int>(tracks_.size()); ++i) {
    if (tracks_[i].log_posterior.empty() || tracks_[i].close_views == 0) continue;
    const double p = TargetProbability(i, target);
    if (p > best_p) best_p = p, best = i;
  }
  return best;
}

double TableEvidence::OnTableProbability(int target) const {
  double none = 1.0;
  for (int i = 0; i < static_cast<int>(tracks_.size()); ++i)
    none *= 1.0 - TargetProbability(i, target);
  return 1.0 - none;
}

Verdict TableEvidence::Decide(int target, const VerificationThresholds& t) const {
  const int best = BestTrack(target);
  if (best >= 0 && TargetProbability(best, target) >= t.accept) return Verdict::kFound;
  const bool all_scored = std::all_of(tracks_.begin(), tracks_.end(),
                                      [](const Track& k) { return !k.log_posterior.empty(); });
  if (views_ > 0 && all_scored && OnTableProbability(target) < t.reject) return Verdict::kAbsent;
  return Verdict::kUndecided;
}

namespace {

int LabelsOf(const VisitSample& s) {
  for (const auto& v : s.views)
    for (const auto& c : v)
      if (!c.posterior.empty()) return static_cast<int>(c.posterior.size());
  return 0;
}

// A visit of `s` replayed view by view, each track with the true label of its latest cluster.
struct Replay {
  Replay(const VisitSample& s, double associate_m) : s(s), evidence(LabelsOf(s), associate_m) {}
  void Add(std::size_t v) {
    const std::vector<int> track_of = evidence.AddView(s.views[v]);
    truth.resize(evidence.tracks().size(), -1);
    for (std::size_t c = 0; c < track_of.size(); ++c) truth[track_of[c]] = s.truth[v][c];
  }
  // The best track for `target` is the target.
  bool Right(int target) const {
    const int best = evidence.BestTrack(target);
    return best >= 0 && truth[best] == target;
  }
  const VisitSample& s;
  TableEvidence evidence;
  std::vector<int> truth;  // per track
};

using HomeTarget = std::pair<long long, int>;

// Every (visit, target) decided with `t`, as EvaluateVerification counts them; and, if asked,
// the (home, target) pairs some visit found.
VerificationFit DecideVisits(const std::vector<VisitSample>& samples,
                             const VerificationThresholds& t, std::set<HomeTarget>* found) {
  VerificationFit fit;
  fit.thresholds = t;
  for (const VisitSample& s : samples) {
    if (s.views.size() != s.truth.size())
      throw std::invalid_argument("EvaluateVerification: one truth list per view");
    for (int target : s.targets) {
      bool present = false;
      for (const auto& v : s.truth) present = present || std::count(v.begin(), v.end(), target);
      Replay r(s, t.associate_m);
      Verdict verdict = Verdict::kUndecided;
      for (std::size_t v = 0; v < s.views.size() && verdict == Verdict::kUndecided; ++v) {
        r.Add(v);
        verdict = r.evidence.Decide(target, t);
      }
      ++fit.decisions;
      fit.present += present;
      switch (verdict) {
        case Verdict::kFound:
          ++fit.found;
          fit.found_right += r.Right(target);
          if (found) found->insert({s.home, target});
          break;
        case Verdict::kAbsent:
          ++fit.absent;
          fit.absent_wrong += present;
          break;
        case Verdict::kUndecided:
          ++fit.undecided;
          break;
      }
    }
  }
  return fit;
}

// Per (home, target) that no visit found: (best elimination share over the home's visits,
// every view fused; its track is the target).
std::vector<std::pair<double, bool>> EliminationCases(const std::vector<VisitSample>& samples,
                                                      double associate_m,
                                                      const std::set<HomeTarget>& found) {
  struct Visit {
    double best{0}, here{0};
    bool right{false};
  };
  std::map<HomeTarget, std::vector<Visit>> per_pair;
  for (const VisitSample& s : samples) {
    for (int target : s.targets) {
      const HomeTarget key{s.home, target};
      if (found.count(key)) continue;
      Replay r(s, associate_m);
      for (std::size_t v = 0; v < s.views.size(); ++v) r.Add(v);
      const int best = r.evidence.BestTrack(target);
      per_pair[key].push_back({best < 0 ? 0.0 : r.evidence.TargetProbability(best, target),
                               r.evidence.OnTableProbability(target), r.Right(target)});
    }
  }
  std::vector<std::pair<double, bool>> out;
  for (const auto& [key, visits] : per_pair) {
    double sum = 0;
    const Visit* best = nullptr;
    for (const Visit& v : visits) {
      sum += v.here;
      if (v.best > (best ? best->best : 0.0)) best = &v;
    }
    if (!best || sum <= 0) continue;
    out.emplace_back(best->best / sum, best->right);
  }
  return out;
}

void CountEliminations(const std::vector<std::pair<double, bool>>& cases, VerificationFit* fit) {
  fit->elimination_pairs = static_cast<int>(cases.size());
  fit->eliminated = fit->eliminated_right = 0;
  for (const auto& [share, right] : cases) {
    if (share < fit->thresholds.eliminate) continue;
    ++fit->eliminated;
    fit->eliminated_right += right;
  }
}

}  // namespace

VerificationFit EvaluateVerification(const std::vector<VisitSample>& samples,
                                     const VerificationThresholds& t) {
  std::set<HomeTarget> found;
  VerificationFit fit = DecideVisits(samples, t, &found);
  CountEliminations(EliminationCases(samples, t.associate_m, found), &fit);
  return fit;
}

VerificationFit FitVerification(const std::vector<VisitSample>& samples, double precision,
                                double miss_rate, double associate_m) {
  if (!(precision > 0 && precision < 1))
    throw std::invalid_argument("FitVerification: precision must be in (0, 1)");
  if (!(miss_rate >= 0 && miss_rate < 1))
    throw std::invalid_argument("FitVerification: miss_rate must be in [0, 1)");
  // From the strictest accept threshold down, while the found decisions keep the precision.
  const std::vector<double> accepts = {0.9999, 0.9995, 0.999, 0.998, 0.995, 0.99, 0.98,
                                       0.97,   0.96,   0.95,  0.93,  0.9,   0.85, 0.8,
                                       0.75,   0.7,    0.65,  0.6,   0.55,  0.5};
  std::vector<VerificationFit> tried;
  std::vector<VerificationPoint> curve;
  for (double a : accepts) {
    tried.push_back(DecideVisits(samples, {a, 0.0, associate_m}, nullptr));
    const VerificationFit& f = tried.back();
    if (f.present == 0) throw std::invalid_argument("FitVerification: no target on any table");
    curve.push_back({a, f.precision(), f.recall(), f.found});
  }
  // The first (strictest) point is kept even if short of the precision.
  std::size_t chosen = 0;
  while (chosen + 1 < tried.size() &&
         (tried[chosen + 1].found == 0 || tried[chosen + 1].precision() >= precision))
    ++chosen;
  if (tried[0].found > 0 && tried[0].precision() < precision) chosen = 0;
  VerificationFit fit = tried[chosen];
  // From the most lenient reject threshold up, while few visits of a present target end absent.
  const std::vector<double> rejects = {0.001, 0.002, 0.005, 0.01, 0.02, 0.03, 0.05,
                                       0.07,  0.1,   0.15,  0.2,  0.3,  0.4,  0.5};
  for (double r : rejects) {
    if (r >= fit.thresholds.accept) break;
    VerificationFit f = DecideVisits(samples, {fit.thresholds.accept, r, associate_m}, nullptr);
    if (f.absent_wrong > miss_rate * f.present) break;
    fit = f;
  }
  // The fitted thresholds' decisions once more, for which pairs some visit found; then, from
  // the strictest elimination share down, while its acceptances keep the precision.
  std::set<HomeTarget> found;
  fit = DecideVisits(samples, fit.thresholds, &found);
  const auto cases = EliminationCases(samples, associate_m, found);
  CountEliminations(cases, &fit);
  for (double a : accepts) {
    VerificationFit f = fit;
    f.thresholds.eliminate = a;
    CountEliminations(cases, &f);
    if (f.eliminated > 0 && f.eliminated_right < precision * f.eliminated) break;
    fit = f;
  }
  fit.precision_target = precision;
  fit.miss_rate_target = miss_rate;
  fit.curve = std::move(curve);
  return fit;
}

}  // namespace seekbench::perception
