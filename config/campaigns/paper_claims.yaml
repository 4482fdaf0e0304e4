# The paper's eight claims over 200 realizations of wind, noise and model error each, with the
# model error drawn per run within Table 5's ranges (sampled) and at the paper's fixed maximum
# variation (max), reported separately; the two algorithms compared on the same realizations.
name: paper_claims
description: "The eight paper experiments over 200 realizations each, model error sampled within Table 5 and at its maximum"
scenarios: [fig07_vel_open, fig08_vel, fig09_vel_3dof, fig10_vel_impulse,
            fig11_acc_open, fig12_acc, fig13_acc_3dof, fig14_acc_impulse]
seed: 2026
realizations: 200
grid:
  model_error.mode: [sampled, max]
compare:
  - [fig07_vel_open, fig11_acc_open]
  - [fig08_vel, fig12_acc]
  - [fig09_vel_3dof, fig13_acc_3dof]
  - [fig10_vel_impulse, fig14_acc_impulse]
