#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Built twice: once in area "evaluation" (Judge) and once in "modeling" (Cheater); the platform
// restricts "Truth" to evaluation modules.
class JUDGE_NAME : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&JUDGE_NAME::truth_, "Truth").provide(&JUDGE_NAME::out_, JUDGE_OUTPUT);
  }
  void update() override { out_->value = truth_->value; }

 private:
  fovea::In<Number> truth_;
  fovea::Out<Number> out_;
};
FOVEA_MODULE(JUDGE_NAME, "Reads the ground truth")
