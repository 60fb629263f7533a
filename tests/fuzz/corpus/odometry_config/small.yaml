max_features: 200
threads: 1
bundle_adjustment: false
graph: dense
depth_prior_weight: 0.5
