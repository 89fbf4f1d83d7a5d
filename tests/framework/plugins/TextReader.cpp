#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Reads "Raw" as Text although Producer provides it as Number.
class TextReader : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) { d.require<Text>("Raw").provide<Text>("Message"); }
  void update() override {}
};
FOVEA_MODULE(TextReader, "Requires Raw as a Text")
