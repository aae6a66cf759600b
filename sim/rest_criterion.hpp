#pragma once
// The end of a casting: the mix has come to rest once the root-mean-square speed of the fluid,
// sqrt(2 E_k / M), has stayed below a threshold for a given time. It only counts once every gate
// is open, so a hopper waiting for its gate is not taken for a finished casting. A mean and not
// the maximum: a drop still falling from the outlet lip must not keep a settled run going for
// ever, while a hopper that is still draining keeps the mean up.
namespace fibresph {

class RestCriterion {
 public:
  RestCriterion(double speed, double duration) : speed_(speed), duration_(duration) {}

  bool enabled() const { return speed_ > 0.0; }

  // Called after every step; true once the fluid has been at rest for the whole duration.
  bool update(double time, double rms_speed, bool gates_pending) {
    if (!enabled()) return false;
    if (gates_pending || rms_speed >= speed_) {
      resting_since_ = -1.0;
      return false;
    }
    if (resting_since_ < 0.0) resting_since_ = time;
    return time - resting_since_ >= duration_ * (1.0 - 1e-9);
  }
  // Time from which the fluid has been at rest (negative when it is moving).
  double resting_since() const { return resting_since_; }
  void restore(double resting_since) { resting_since_ = resting_since; }

 private:
  double speed_, duration_;
  double resting_since_ = -1.0;
};

}  // namespace fibresph
