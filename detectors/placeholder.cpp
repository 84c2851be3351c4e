namespace rescue::detectors {}
