#include "../TestRepresentations.h"
#include "fovea/Module.h"

class Doubler : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&Doubler::raw_, "Raw").provide(&Doubler::doubled_, "Doubled");
  }
  void update() override { doubled_->value = 2.0 * raw_->value; }

 private:
  fovea::In<Number> raw_;
  fovea::Out<Number> doubled_;
};
FOVEA_MODULE(Doubler, "Doubled = 2 Raw")
