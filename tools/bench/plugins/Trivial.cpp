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
    if (TRIVIAL_INDEX > 0) d.require<Tick>("T" + std::to_string(TRIVIAL_INDEX - 1));
    d.provide<Tick>("T" + std::to_string(TRIVIAL_INDEX));
  }
  void update() override {
    const double previous = TRIVIAL_INDEX > 0 ? input<Tick>(input_).value : 0.0;
    output<Tick>(output_).value = previous + 1.0;
  }

 private:
  const std::string input_ = "T" + std::to_string(TRIVIAL_INDEX - 1);
  const std::string output_ = "T" + std::to_string(TRIVIAL_INDEX);
};
FOVEA_MODULE(TRIVIAL_NAME, "Trivial chain module for the scheduler benchmark")
