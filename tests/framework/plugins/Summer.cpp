#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Inputs named by a parameter, like the obstacle map fusion's list of layers.
struct SummerParameters {
  std::vector<std::string> inputs = {"Raw"};
};

class Summer : public fovea::Module<SummerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.requireEach<Number>("inputs").provide<Number>("Sum");
    d.parameter("inputs", &Params::inputs, "names of the Number representations to add");
  }
  void update() override {
    double sum = 0;
    for (const auto& name : params.inputs) sum += input<Number>(name).value;
    output<Number>("Sum").value = sum;
  }
};
FOVEA_MODULE(Summer, "Sum of the inputs named in 'inputs'")
