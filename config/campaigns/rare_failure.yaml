# A rare failure, from 10,000 realizations (docs/campaigns.md, "Studies"): how often does the
# velocity level's max error on the paper's circle (Fig 8 setting: wind, noise, model error sampled
# within Table 5) cross 5 mm? tools/exceedance.py reads the share and its Wilson interval from the
# rows. Run on the batched engine; a short trace (every 0.1 s) keeps the rows small.
name: rare_failure
description: "The velocity level on the paper's circle over 10,000 realizations: the share whose path max exceeds 5 mm"
scenarios: [fig08_vel]
seed: 2028
realizations: 10000
trace_every: 0.1
grid:
  model_error.mode: [sampled]
