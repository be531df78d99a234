#include "perception/verification.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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
  std::vector<ClusterEvidence> out(recognitions.size());
  for (std::size_t i = 0; i < recognitions.size(); ++i) {
    out[i].centroid_W = centroids_W[i];
    const Recognition& r = recognitions[i];
    const std::vector<std::string>& labels = recognizer.labels();  // sorted
    if (r.geometry_score.empty() && r.appearance_score.empty()) {
      // No cue scores (a recognition from elsewhere, e.g. privileged): its top-k as they are,
      // the rest of the mass spread over the other labels.
      if (r.top_k.empty() || labels.empty()) continue;
      std::vector<double> p(labels.size(), -1.0);
      double mass = 0;
      for (const auto& [label, posterior] : r.top_k) {
        const auto it = std::lower_bound(labels.begin(), labels.end(), label);
        if (it == labels.end() || *it != label) continue;
        p[it - labels.begin()] = posterior;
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
    if (out[i].posterior.size() != recognizer.labels().size())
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

std::vector<int> TableEvidence::AddView(const std::vector<ClusterEvidence>& clusters) {
  ++views_;
  // Pairs within reach, nearest first; each cluster and each existing track taken once.
  std::vector<std::tuple<double, int, int>> pairs;  // (distance, cluster, track)
  const int old_tracks = static_cast<int>(tracks_.size());
  for (int c = 0; c < static_cast<int>(clusters.size()); ++c) {
    for (int t = 0; t < old_tracks; ++t) {
      const double d = (clusters[c].centroid_W - tracks_[t].centroid_W).norm();
      if (d <= associate_m_) pairs.emplace_back(d, c, t);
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
    if (tracks_[i].log_posterior.empty()) continue;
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

// Per (home, target) that no visit found: (best elimination share, its track is the target).
std::vector<std::pair<double, bool>> EliminationCases(
    const std::vector<VisitSample>& samples, const VerificationThresholds& t,
    const std::map<std::pair<long long, int>, bool>& found) {
  std::map<std::pair<long long, int>, std::vector<std::pair<double, double>>> per_pair;
  std::map<std::pair<long long, int>, std::vector<bool>> right;
  for (const VisitSample& s : samples) {
    for (int target : s.targets) {
      const auto key = std::make_pair(s.home, target);
      if (found.count(key) && found.at(key)) continue;
      TableEvidence e(LabelsOf(s), t.associate_m);
      std::vector<int> track_truth;
      for (std::size_t v = 0; v < s.views.size(); ++v) {
        const std::vector<int> track_of = e.AddView(s.views[v]);
        track_truth.resize(e.tracks().size(), -1);
        for (std::size_t c = 0; c < track_of.size(); ++c) track_truth[track_of[c]] = s.truth[v][c];
      }
      const int best = e.BestTrack(target);
      per_pair[key].emplace_back(best < 0 ? 0.0 : e.TargetProbability(best, target),
                                 e.OnTableProbability(target));
      right[key].push_back(best >= 0 && track_truth[best] == target);
    }
  }
  std::vector<std::pair<double, bool>> out;
  for (const auto& [key, visits] : per_pair) {
    double sum = 0, best_p = 0;
    int best = -1;
    for (std::size_t i = 0; i < visits.size(); ++i) {
      sum += visits[i].second;
      if (visits[i].first > best_p) best_p = visits[i].first, best = static_cast<int>(i);
    }
    if (best < 0 || sum <= 0) continue;
    out.emplace_back(best_p / sum, right.at(key)[best]);
  }
  return out;
}

}  // namespace

VerificationFit EvaluateVerification(const std::vector<VisitSample>& samples,
                                     const VerificationThresholds& t) {
  VerificationFit fit;
  fit.thresholds = t;
  std::map<std::pair<long long, int>, bool> found;  // (home, target): some visit found it
  for (const VisitSample& s : samples) {
    if (s.views.size() != s.truth.size())
      throw std::invalid_argument("EvaluateVerification: one truth list per view");
    const int labels = LabelsOf(s);
    for (int target : s.targets) {
      bool present = false;
      for (const auto& v : s.truth) present = present || std::count(v.begin(), v.end(), target);
      TableEvidence e(labels, t.associate_m);
      std::vector<int> track_truth;
      Verdict verdict = Verdict::kUndecided;
      for (std::size_t v = 0; v < s.views.size() && verdict == Verdict::kUndecided; ++v) {
        const std::vector<int> track_of = e.AddView(s.views[v]);
        track_truth.resize(e.tracks().size(), -1);
        for (std::size_t c = 0; c < track_of.size(); ++c) track_truth[track_of[c]] = s.truth[v][c];
        verdict = e.Decide(target, t);
      }
      ++fit.decisions;
      fit.present += present;
      switch (verdict) {
        case Verdict::kFound:
          ++fit.found;
          fit.found_right += track_truth[e.BestTrack(target)] == target;
          found[{s.home, target}] = true;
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
  for (const auto& [share, right] : EliminationCases(samples, t, found)) {
    ++fit.elimination_pairs;
    if (share < t.eliminate) continue;
    ++fit.eliminated;
    fit.eliminated_right += right;
  }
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
    tried.push_back(EvaluateVerification(samples, {a, 0.0, associate_m}));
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
    VerificationFit f = EvaluateVerification(samples, {fit.thresholds.accept, r, associate_m});
    if (f.absent_wrong > miss_rate * f.present) break;
    fit = f;
  }
  // From the strictest elimination share down, while its acceptances keep the precision.
  for (double a : accepts) {
    VerificationThresholds t = fit.thresholds;
    t.eliminate = a;
    const VerificationFit f = EvaluateVerification(samples, t);
    if (f.eliminated > 0 && f.eliminated_right < precision * f.eliminated) break;
    fit = f;
  }
  fit.precision_target = precision;
  fit.miss_rate_target = miss_rate;
  fit.curve = std::move(curve);
  return fit;
}

}  // namespace seekbench::perception
