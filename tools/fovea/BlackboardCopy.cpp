#include "BlackboardCopy.h"

#include "representations/perception/VisionDebugImage.h"
#include "representations/platform/CameraImage.h"

namespace fovea::cli {

namespace {

template <class T>
void ownPixels(Blackboard::Entry& entry, bool images) {
  if (entry.type->name != RepresentationTraits<T>::name) return;
  cv::Mat& image = static_cast<T*>(entry.data.get())->image;
  image = images ? image.clone() : cv::Mat();
}

}  // namespace

BlackboardCopy::BlackboardCopy(const Pipeline& pipeline, bool images) {
  for (const std::string& name : pipeline.blackboard().names()) {
    const Blackboard::Entry* source = pipeline.blackboard().find(name);
    Blackboard::Entry& copy = board_.add(name, *source->type);
    source->type->copy(copy.data.get(), source->data.get());
    ownPixels<CameraImage>(copy, images);
    ownPixels<VisionDebugImage>(copy, images);
    if (std::string provider = pipeline.providerOf(name); !provider.empty()) providers_[name] = std::move(provider);
  }
}

std::string BlackboardCopy::providerOf(const std::string& name) const {
  const auto it = providers_.find(name);
  return it == providers_.end() ? std::string() : it->second;
}

}  // namespace fovea::cli
