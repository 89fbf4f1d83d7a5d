#include "../TestRepresentations.h"
#include "fovea/Module.h"

// USES "Doubled": not ordered after its provider, so it sees last cycle's value.
class Echo : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.use<Number>("Doubled").provide<Number>("Echo"); }
  void update() override { output<Number>("Echo").value = input<Number>("Doubled").value; }
};
FOVEA_MODULE(Echo, "Echo = last Doubled")
