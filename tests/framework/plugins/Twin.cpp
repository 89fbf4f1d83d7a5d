#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Provides two representations, one of which Producer provides too.
class Twin : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.provide<Number>("Twin").provide<Number>("Raw"); }
  void update() override {}
};
FOVEA_MODULE(Twin, "Provides Twin and Raw")
