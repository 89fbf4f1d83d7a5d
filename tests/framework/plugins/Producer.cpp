// Provides "Raw": step, 2 step, 3 step, ... one per cycle.
#include "../TestRepresentations.h"
#include "fovea/Module.h"

struct ProducerParameters {
  double step = 1.0;
  int repeat = 1;
  bool enabled = true;
  std::string label = "raw";
  std::vector<double> weights = {1.0, 2.0};
};

class Producer : public fovea::Module<ProducerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.provide(&Producer::raw_, "Raw");
    d.parameter("step", &Params::step, "increment per cycle").withUnit("m").range(0.0, 100.0);
    d.parameter("repeat", &Params::repeat, "increments per cycle").range(1, 10);
    d.parameter("enabled", &Params::enabled, "whether to count at all");
    d.parameter("label", &Params::label, "a name");
    d.parameter("weights", &Params::weights, "some weights").range(0.0, 10.0);
  }
  void update() override {
    if (params.enabled) raw_->value += params.step * params.repeat;
  }

 private:
  fovea::Out<Number> raw_;
};
FOVEA_MODULE(Producer, "Counts up by a step every cycle")
