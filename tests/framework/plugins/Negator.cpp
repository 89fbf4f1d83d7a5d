#include "../TestRepresentations.h"
#include "fovea/Module.h"

// An alternative provider of "Doubled", to swap through an overlay.
class Negator : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&Negator::raw_, "Raw").provide(&Negator::doubled_, "Doubled");
  }
  void update() override { doubled_->value = -raw_->value; }

 private:
  fovea::In<Number> raw_;
  fovea::Out<Number> doubled_;
};
FOVEA_MODULE(Negator, "Doubled = -Raw")
