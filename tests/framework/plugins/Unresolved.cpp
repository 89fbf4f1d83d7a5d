#include "../TestRepresentations.h"
#include "fovea/Module.h"

// References a function that no library defines, so the loader must refuse it.
void foveaTestFunctionThatDoesNotExist();

class Unresolved : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.provide(&Unresolved::out_, "Unresolved"); }
  void update() override { foveaTestFunctionThatDoesNotExist(); }

 private:
  fovea::Out<Number> out_;
};
FOVEA_MODULE(Unresolved, "Has an undefined symbol")
