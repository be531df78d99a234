#include "eval/episode/stages.h"

namespace seekbench::eval {

PickWatch::PickWatch(double query_start_s, double rest_z_m, const PickParams& params)
    : start_s_(query_start_s), rest_z_m_(rest_z_m), params_(params) {}

PickWatch::Change PickWatch::Update(double t, double z_m, bool in_hand) {
  constexpr double kEps = 1e-9;
  if (handed_) return Change::kNone;
  // Picked once lifted; held from then on while in the hand, at any height (held out to the
  // person, say).
  const bool up = in_hand && (holding_ || z_m >= rest_z_m_ + params_.lift_m);
  if (up) {
    out_since_.reset();
    if (!up_since_) up_since_ = t;
    if (!holding_ && t - *up_since_ >= params_.hold_s - kEps) {
      holding_ = true;
      if (!picked_s_) picked_s_ = t - start_s_;
      return Change::kPicked;
    }
    return Change::kNone;
  }
  up_since_.reset();
  if (!holding_) return Change::kNone;
  if (!out_since_) out_since_ = t;
  if (t - *out_since_ < params_.drop_s - kEps) return Change::kNone;
  return Drop();
}

PickWatch::Change PickWatch::EndQuery() {
  if (handed_ || !holding_ || !out_since_) return Change::kNone;
  return Drop();
}

PickWatch::Change PickWatch::Drop() {
  holding_ = false;
  out_since_.reset();
  ++drops_;
  return Change::kDropped;
}

}  // namespace seekbench::eval
