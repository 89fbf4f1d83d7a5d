#include "../TestRepresentations.h"
#include "fovea/Module.h"

// USES "Doubled" and reports what its handle saw: the value, and whether anything provides it.
class Observer : public fovea::Module<> {
 public:
  static void declare(fovea::Declaration& d) {
    d.use(&Observer::doubled_, "Doubled")
        .provide(&Observer::value_, "Observed")
        .provide(&Observer::provided_, "ObservedProvided");
  }
  void update() override {
    value_->value = doubled_->value;
    provided_->value = doubled_.provided() ? 1.0 : 0.0;
  }

 private:
  fovea::In<Number> doubled_;
  fovea::Out<Number> value_;
  fovea::Out<Number> provided_;
};

FOVEA_MODULE(Observer, "Observed = last Doubled; ObservedProvided = 1 if Doubled has a provider, else 0")
