#include "../TestRepresentations.h"
#include "fovea/Module.h"

// An alternative provider of "Doubled", to swap through an overlay.
class Negator : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require<Number>("Raw").provide<Number>("Doubled"); }
  void update() override { output<Number>("Doubled").value = -input<Number>("Raw").value; }
};
FOVEA_MODULE(Negator, "Doubled = -Raw")
