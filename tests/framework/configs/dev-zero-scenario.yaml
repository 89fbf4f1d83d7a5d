# `fovea check` used to read this scenario forever.
scenario: /dev/zero
providers: {}
