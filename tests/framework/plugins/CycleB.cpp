#include "../TestRepresentations.h"
#include "fovea/Module.h"

class CycleB : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require<Number>("A").provide<Number>("B"); }
  void update() override {}
};
FOVEA_MODULE(CycleB, "Requires A, provides B")
