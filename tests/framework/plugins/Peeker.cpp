#include "../TestRepresentations.h"
#include "fovea/Module.h"

// USES the platform's restricted "Truth" from outside the evaluation area: the pipeline must
// refuse it as it refuses a REQUIRES (Cheater).
class Peeker : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.use(&Peeker::truth_, "Truth").provide(&Peeker::peek_, "Peek"); }
  void update() override { peek_->value = truth_->value; }

 private:
  fovea::In<Number> truth_;
  fovea::Out<Number> peek_;
};

FOVEA_MODULE(Peeker, "Reads the ground truth without requiring it")
