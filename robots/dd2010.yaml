# DD2010 (Darmstadt Dribblers, based on the HR30 by the Hajime research institute): the paper's
# robot. 21 DOF, Robotis Dynamixel servos (18 x RX-28, 3 x RX-64), FitPC2 (Atom Z530 1.6 GHz).
# The paper gives no kinematic or camera numbers; every value below it does not state is an
# assumption for a ~0.6 m KidSize robot of 2010 and says so.
# Robot frame: origin on the ground between the feet, x forward, y left, z up. SI units.
name: DD2010
body:
  height: 0.6          # assumption: ~0.6 m tall KidSize robot, top of the head
  radius: 0.12         # assumption: the cylinder others see (shoulder half-width)
head:
  neckOffset: [0.0, 0.0, 0.50]    # assumption: pan/tilt axes 0.5 m above the ground
  cameraOffset: [0.03, 0.0, 0.05] # assumption: camera 3 cm ahead of, 5 cm above the tilt axis
  cameraPitch: 0.0                # camera looks along the head's x axis
  panMin: -2.356194490192345      # REFERENCE: pan +-135 deg
  panMax: 2.356194490192345
  tiltMin: -0.5236                # assumption: -30 deg (up); positive tilt looks down
  tiltMax: 1.2217                 # assumption: 70 deg down, the torso blocks more
  maxSpeed: 6.0                   # REFERENCE: teams limit RX-28 look motions to ~6 rad/s ...
  maxAcceleration: 14.0           # ... and ~14 rad/s^2
walk:
  maxForwardSpeed: 0.25           # assumption: m/s
  maxBackwardSpeed: 0.1           # assumption
  maxSidewaysSpeed: 0.1           # assumption
  maxTurnSpeed: 1.0               # assumption: rad/s
  maxAcceleration: 0.4            # assumption: m/s^2 per axis
  maxAngularAcceleration: 2.0     # assumption: rad/s^2
  swayRollAmplitude: 0.06         # assumption: ~3.5 deg lateral sway over each stance foot
  swayPitchAmplitude: 0.02        # assumption: ~1 deg forward/back rocking per step
  stepFrequency: 1.4              # assumption: gait cycles per second (2.8 steps/s)
camera:
  width: 640                      # assumption: a VGA USB camera, the usual choice in 2010
  height: 480
  horizontalFov: 1.1345           # assumption: 65 deg
  pixelNoise: 4.0                 # assumption: intensity levels (0-255), an indoor webcam
  exposureTime: 0.01              # assumption: s, 10 ms under hall lighting
noise:
  jointAngle: 0.005               # assumption: rad, ~ the RX-28's 0.29 deg resolution
  imuAngle: 0.01                  # assumption: rad, torso roll/pitch from the accelerometer
  gyro: 0.02                      # assumption: rad/s
  acc: 0.1                        # assumption: m/s^2
  odometryTranslation: 0.1        # assumption: 10 % of the distance walked (1 sigma)
  odometryRotation: 0.1           # assumption: 10 % of the angle turned
  odometryRotationPerMetre: 0.05  # assumption: rad of heading error per m walked
  kickSpeed: 0.15                 # assumption: share of the requested ball speed (1 sigma); simulator only
  kickDirection: 0.1              # assumption: rad (1 sigma), a foot meeting the ball off-centre; simulator only
angularUncertainty:               # REFERENCE "Camera projection and uncertainty"
  standingTilt: 0.02
  standingPan: 0.04
  walkingTilt: 0.04
  walkingPan: 0.04
