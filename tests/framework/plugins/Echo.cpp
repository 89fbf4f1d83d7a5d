#include "../TestRepresentations.h"
#include "fovea/Module.h"

// USES "Doubled": not ordered after its provider, so it sees last cycle's value.
class Echo : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.use(&Echo::doubled_, "Doubled").provide(&Echo::echo_, "Echo"); }
  void update() override { echo_->value = doubled_->value; }

 private:
  fovea::In<Number> doubled_;
  fovea::Out<Number> echo_;
};
FOVEA_MODULE(Echo, "Echo = last Doubled")
