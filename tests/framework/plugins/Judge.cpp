#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Built twice: once in area "evaluation" (Judge) and once in "modeling" (Cheater); the platform
// restricts "Truth" to evaluation modules.
class JUDGE_NAME : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require<Number>("Truth").provide<Number>(JUDGE_OUTPUT); }
  void update() override { output<Number>(JUDGE_OUTPUT).value = input<Number>("Truth").value; }
};
FOVEA_MODULE(JUDGE_NAME, "Reads the ground truth")
