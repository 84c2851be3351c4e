namespace rescue::experiments {}
