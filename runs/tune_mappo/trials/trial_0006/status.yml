state: complete
run_id: 6f042d2c30e7455db05908ac1ae8ed19
timesteps: 2048000
files:
  best_policy.pt: b617c5e083819db8d45418ec6185ae417fd82f9a869f997819663e60e1095c6f
  policy.pt: 15774f7f48eb7585288543423395f8a51400f6dc94da4a57973195de4d46099d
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
pid: 20963
host: vm
records:
  config.yml: c8272f0eac6d72fc1475dd3462cbdbb336eb4d40da0b4babae99ec5109e5a4eb
  args.yml: fbbc171d32f86d9c23746dac23e83a96b91d551e10ceebcefd7566eabd4071ef
  hyperparams.yml: 864ceef16f3a3f8e5fde9ef0037f3730a8ca98206b6a3e213f171e939a76dc3c
