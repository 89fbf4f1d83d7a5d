#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Compiled with FOVEA_ABI_VERSION=999 to stand for a plugin built against another framework.
class StaleAbi : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.provide(&StaleAbi::stale_, "Stale"); }
  void update() override {}

 private:
  fovea::Out<Number> stale_;
};
FOVEA_MODULE(StaleAbi, "Built against another ABI")
