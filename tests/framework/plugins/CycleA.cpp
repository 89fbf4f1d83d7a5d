#include "../TestRepresentations.h"
#include "fovea/Module.h"

class CycleA : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require(&CycleA::b_, "B").provide(&CycleA::a_, "A"); }
  void update() override {}

 private:
  fovea::In<Number> b_;
  fovea::Out<Number> a_;
};
FOVEA_MODULE(CycleA, "Requires B, provides A")
