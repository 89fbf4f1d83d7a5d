# A generic current KidSize robot (in the spirit of Wolfgang-OP, ~0.8 m). Not a specific team's
# measured robot: every number is an assumption for a typical robot of today unless REFERENCE gives it.
# Robot frame: origin on the ground between the feet, x forward, y left, z up. SI units.
name: ModernKidSize
body:
  height: 0.8                     # assumption (KidSize allows 0.4-1.0 m)
  radius: 0.14                    # assumption
head:
  neckOffset: [0.0, 0.0, 0.68]    # assumption
  cameraOffset: [0.05, 0.0, 0.06] # assumption
  cameraPitch: 0.0                # assumption: the camera looks along the head
  panMin: -2.356194490192345      # REFERENCE: +-135 deg
  panMax: 2.356194490192345       # REFERENCE: +-135 deg
  tiltMin: -0.5236                # assumption: -30 deg up
  tiltMax: 1.3963                 # assumption: 80 deg down
  maxSpeed: 6.0                   # REFERENCE: teams limit look motions to about 6 rad/s ...
  maxAcceleration: 14.0           # ... and 14 rad/s^2
walk:
  maxForwardSpeed: 0.35           # assumption
  maxBackwardSpeed: 0.15          # assumption
  maxSidewaysSpeed: 0.15          # assumption
  maxTurnSpeed: 1.2               # assumption
  maxAcceleration: 0.5            # assumption
  maxAngularAcceleration: 2.5     # assumption
  swayRollAmplitude: 0.04         # assumption: a better-damped gait than 2010's
  swayPitchAmplitude: 0.015       # assumption
  stepFrequency: 1.2              # assumption
camera:
  width: 640                      # REFERENCE: 640 x 480 ...
  height: 480                     # ... (REFERENCE)
  horizontalFov: 1.3962634015954636  # ... with ~80 deg horizontal field of view
  pixelNoise: 2.0                 # assumption: a global-shutter industrial camera
  exposureTime: 0.004             # assumption: s
noise:
  jointAngle: 0.0015              # assumption: rad, 12-bit encoders
  imuAngle: 0.005                 # assumption
  gyro: 0.01                      # assumption
  acc: 0.05                       # assumption
  odometryTranslation: 0.08       # assumption
  odometryRotation: 0.08          # assumption
  odometryRotationPerMetre: 0.04  # assumption
angularUncertainty:
  standingTilt: 0.02              # assumption: REFERENCE's typical sigmas (measured on the paper's robot), rad
  standingPan: 0.04               # assumption: REFERENCE's typical sigmas (measured on the paper's robot), rad
  walkingTilt: 0.04               # assumption: REFERENCE's typical sigmas (measured on the paper's robot), rad
  walkingPan: 0.04                # assumption: REFERENCE's typical sigmas (measured on the paper's robot), rad
errors:
  whiteBalance: 5500              # assumption: K, white balance fixed by hand for daylight (simulator only)
