// Built 20 times as Trivial0 .. Trivial19: a chain where module i reads T(i-1) and writes T(i),
// so the scheduler benchmark measures the framework's cost, not the modules'.
#include <string>

#include "fovea/Module.h"

/// A counter for the scheduler benchmark.
struct Tick {
  double value = 0.0;  ///< dimensionless
  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(value));
  }
};
FOVEA_REPRESENTATION(Tick, 1);

class TRIVIAL_NAME : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    if (TRIVIAL_INDEX > 0) d.require(&TRIVIAL_NAME::previous_, "T" + std::to_string(TRIVIAL_INDEX - 1));
    d.provide(&TRIVIAL_NAME::tick_, "T" + std::to_string(TRIVIAL_INDEX));
  }
  void update() override {
    const double previous = TRIVIAL_INDEX > 0 ? previous_->value : 0.0;
    tick_->value = previous + 1.0;
  }

 private:
  fovea::In<Tick> previous_;
  fovea::Out<Tick> tick_;
};
FOVEA_MODULE(TRIVIAL_NAME, "Trivial chain module for the scheduler benchmark")
