#include <string>
#include <vector>

#include "../TestRepresentations.h"
#include "fovea/Module.h"

struct PolynomialParameters {
  std::vector<std::string> digits = {"Raw"};
};

// An order-sensitive fold over the inputs named in `digits`: p = 10 p + value, first name first.
class Polynomial : public fovea::Module<PolynomialParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.requireEach(&Polynomial::digits_, "digits").provide(&Polynomial::out_, "Polynomial");
    d.parameter("digits", &Params::digits, "names of the Number representations, most significant first");
  }
  void update() override {
    double p = 0.0;
    for (const Number* n : digits_) p = 10.0 * p + n->value;
    out_->value = p;
  }

 private:
  fovea::InList<Number> digits_;
  fovea::Out<Number> out_;
};

FOVEA_MODULE(Polynomial, "Polynomial = sum of 10^k times the k-th last input named in 'digits'")
