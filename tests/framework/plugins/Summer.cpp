#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Inputs named by a parameter, like the obstacle map fusion's list of layers.
struct SummerParameters {
  std::vector<std::string> inputs = {"Raw"};
};

class Summer : public fovea::Module<SummerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.requireEach(&Summer::inputs_, "inputs").provide(&Summer::sum_, "Sum");
    d.parameter("inputs", &Params::inputs, "names of the Number representations to add");
  }
  void update() override {
    double sum = 0;
    for (const Number* n : inputs_) sum += n->value;
    sum_->value = sum;
  }

 private:
  fovea::InList<Number> inputs_;
  fovea::Out<Number> sum_;
};
FOVEA_MODULE(Summer, "Sum of the inputs named in 'inputs'")
