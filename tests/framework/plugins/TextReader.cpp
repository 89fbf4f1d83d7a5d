#include "../TestRepresentations.h"
#include "fovea/Module.h"

// Reads "Raw" as Text although Producer provides it as Number.
class TextReader : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&TextReader::raw_, "Raw").provide(&TextReader::message_, "Message");
  }
  void update() override {}

 private:
  fovea::In<Text> raw_;
  fovea::Out<Text> message_;
};
FOVEA_MODULE(TextReader, "Requires Raw as a Text")
