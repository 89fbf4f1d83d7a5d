#include <stdexcept>

#include "../TestRepresentations.h"
#include "fovea/Module.h"

struct ThrowerParameters {
  int failAtCycle = 2;
};

class Thrower : public fovea::Module<ThrowerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.provide(&Thrower::thrown_, "Thrown");
    d.parameter("failAtCycle", &Params::failAtCycle, "cycle in which update() throws").range(0, 1000000);
  }
  void initialize() override {
    if (params.failAtCycle == 0) throw std::invalid_argument("failAtCycle 0 would fail before the first cycle");
  }
  void update() override {
    if (++cycle_ == params.failAtCycle) throw std::runtime_error("sensor exploded");
  }

 private:
  fovea::Out<Number> thrown_;
  int cycle_ = 0;
};
FOVEA_MODULE(Thrower, "Throws in a configured cycle")
