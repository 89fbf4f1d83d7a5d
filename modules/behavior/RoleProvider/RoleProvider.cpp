// The robot's role from configuration: `initialRole` from the start, `laterRole` from
// `switchTime` on (the paper's timing run: goalie, then striker at 160 s). A negative switchTime
// keeps the initial role for the whole run.

#include <stdexcept>
#include <string>

#include "fovea/Module.h"
#include "representations/behavior/RobotRole.h"
#include "representations/platform/FrameInfo.h"

struct RoleProviderParameters {
  std::string initialRole = "striker";
  double switchTime = -1.0;  ///< s, negative: never
  std::string laterRole = "striker";
};

class RoleProvider : public fovea::Module<RoleProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&RoleProvider::frame_);
    d.provide(&RoleProvider::role_);
    d.parameter("initialRole", &Params::initialRole, "role from the start: goalie, striker or defender");
    d.parameter("switchTime", &Params::switchTime, "time from which laterRole applies; negative: never")
        .withUnit("s")
        .range(-1.0, 1e6);
    d.parameter("laterRole", &Params::laterRole, "role from switchTime on: goalie, striker or defender");
  }

  void initialize() override {
    initial_ = parse("initialRole", params.initialRole);
    later_ = parse("laterRole", params.laterRole);
  }

  void update() override {
    const double now = frame_->time;
    const bool switched = params.switchTime >= 0.0 && now >= params.switchTime;
    const RobotRole::Role role = switched ? later_ : initial_;
    RobotRole& out = *role_;
    if (!started_ || out.role != role) {
      out.role = role;
      out.since = started_ ? now : 0.0;
      started_ = true;
    }
  }

 private:
  static RobotRole::Role parse(const std::string& parameter, const std::string& name) {
    const auto role = roleFromName(name);
    if (!role)
      throw std::invalid_argument(parameter + ": unknown role '" + name + "' (expected goalie, striker or defender)");
    return *role;
  }

  fovea::In<FrameInfo> frame_;
  fovea::Out<RobotRole> role_;
  RobotRole::Role initial_ = RobotRole::Role::striker;
  RobotRole::Role later_ = RobotRole::Role::striker;
  bool started_ = false;
};

FOVEA_MODULE(RoleProvider,
             "The robot's role (goalie, striker, defender) from configuration, with an optional switch at a given time")
