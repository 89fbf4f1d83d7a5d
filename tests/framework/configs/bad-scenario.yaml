# A pipeline whose scenario file is broken: `fovea check` must load the scenario too.
scenario: broken-scenario.txt
providers: {}
