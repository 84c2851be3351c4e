namespace rescue::graph {}
