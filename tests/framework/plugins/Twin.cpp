#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Provides two representations, one of which Producer provides too.
class Twin : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.provide(&Twin::twin_, "Twin").provide(&Twin::raw_, "Raw"); }
  void update() override {}

 private:
  fovea::Out<Number> twin_;
  fovea::Out<Number> raw_;
};
FOVEA_MODULE(Twin, "Provides Twin and Raw")
