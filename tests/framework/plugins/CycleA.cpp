#include "../TestRepresentations.h"
#include "fovea/Module.h"

class CycleA : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require<Number>("B").provide<Number>("A"); }
  void update() override {}
};
FOVEA_MODULE(CycleA, "Requires B, provides A")
