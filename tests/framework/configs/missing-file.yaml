extends: not-there.yaml
