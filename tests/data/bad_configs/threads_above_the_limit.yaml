# 5000 threads: more than any machine quadtune runs on has cores.
# expect: ^{FILE}:5:12: tuning\.threads = 5000: more than the limit limits\.max_threads = 1024 \(raise it
tuning:
  gains: [{name: kp_z, lower: 1, upper: 50}]
  threads: 5000
