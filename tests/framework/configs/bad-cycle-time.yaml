extends: base.yaml
cycleTime: -1
