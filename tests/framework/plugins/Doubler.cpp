#include "../TestRepresentations.h"
#include "fovea/Module.h"

class Doubler : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require<Number>("Raw").provide<Number>("Doubled"); }
  void update() override { output<Number>("Doubled").value = 2.0 * input<Number>("Raw").value; }
};
FOVEA_MODULE(Doubler, "Doubled = 2 Raw")
