#include "../TestRepresentations.h"
#include "fovea/Module.h"

class CycleB : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require(&CycleB::a_, "A").provide(&CycleB::b_, "B"); }
  void update() override {}

 private:
  fovea::In<Number> a_;
  fovea::Out<Number> b_;
};
FOVEA_MODULE(CycleB, "Requires A, provides B")
