// The colour table of the vision chain: compiled once from the `colors` HSV ranges when the
// pipeline starts, so that recalibrating is a YAML edit and classifying a pixel costs one lookup.

#include <map>
#include <string>
#include <vector>

#include "ColorClassifier.h"
#include "fovea/Module.h"
#include "representations/perception/ColorTable.h"

struct ColorTableProviderParameters {
  std::map<std::string, std::vector<double>> colors = ColorClassifier::defaultRanges();  ///< HSV ranges
};

class ColorTableProvider : public fovea::Module<ColorTableProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.provide(&ColorTableProvider::table_);
    d.parameter("colors", &Params::colors,
                "HSV range per colour class (black, white, green, orange, yellow, blue): [hMin, hMax] deg, [sMin, "
                "sMax], [vMin, vMax]");
  }

  // The ranges are fixed for the pipeline's life, and a bad range fails when it is built.
  void initialize() override { table_->classes = ColorClassifier(params.colors).table(); }

  void update() override {}

 private:
  fovea::Out<ColorTable> table_;
};

FOVEA_MODULE(ColorTableProvider, "Colour classes of all BGR values (lookup table) from HSV ranges")
