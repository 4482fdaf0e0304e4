# Issue 25's wind levels: the paper's x-z circle (spatial_fig12_acc: 2-link arm, acceleration-level CLIK,
# the spatial PID holding x and y, noise and the maximum model error) in MIL-F-8785C Dryden turbulence,
# moderate (W20 = 30.0 kt at wind.altitude 3 m, the default; docs/wind.md), in place of the paper's gust sum.
# Prediction, written before running: the specification's horizontal sigma is 2.6 times the paper
# model's (1.515 against 0.579 m/s, tools/wind_spectra.py) and the drag goes as |w| w, so the
# base's disturbance force is several times Fig 12's; the CLIK rejects what moves the base in its plane,
# while the y gust moves the base across it, which the arm cannot follow (spatial_fig12_acc's 2.3 mm is
# set by y). Expected max error: about four times light's, 25-40 mm; claimed below 50 mm.
name: spatial_wind_moderate_acc
description: "Fig 12 in space in moderate MIL-F-8785C turbulence (W20 30.0 kt): acceleration-level CLIK, K_P = 100, K_D = 20, the 2-link arm on the spatial octocopter, noise, maximum model error"
claim:
  text: "the circle in moderate turbulence: max error below 50 mm"
  max_error: 0.050                # [m] on the path and in the hold
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]
trajectory:
  shape: circle
  diameter: 0.15
  center_angle: 1.5707963267948966
  t_path: 7.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true, model: mil_f_8785c, w20_knots: 30.0}
noise: {enabled: true}
model_error: {mode: max}
