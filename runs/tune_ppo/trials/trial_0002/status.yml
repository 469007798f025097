state: complete
run_id: e848328ea8e14e9781f2d94954a8b08b
timesteps: 2001920
files:
  best_model.zip: da7f1f561a5ccec1b1afe125a2546da6be7232bc019d67cdb6908bb4b2fd0f63
  best_vecnormalize.pkl: 0972626c08f2df4746ea883d10a99fe9a68979d97c51c7b9491b200940aec248
  model.zip: 833059c0885eba8ef22d07b65bb64b120fd5c9c701aff88b7cfe1b6e4e4f28f5
  vecnormalize.pkl: a4f7016946879b0e1c47b8e13865c2ce5952f56b9440bc887954c76ab71d10bf
resumes: []
software:
  python: 3.11.7
  machine: x86_64
  swarm-env: 0.2.0
  numpy: 2.4.6
  scipy: 1.17.1
  pymunk: 7.4.0
  gymnasium: 1.2.2
  pettingzoo: 1.28.0
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
pid: 20965
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: 9f1566e2497b4e9c08b89a5481c8fbbb0123297254711a36daf6e4e115e857c3
  hyperparams.yml: 7aecec35cc82335f3c324062cdc82562adbddec6e848dd9f0cdbb69f1dcb8842
