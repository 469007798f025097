# RLlib hyperparameters for swarm-train --backend rllib, keyed by scenario.
#
# "default" applies to every scenario; a scenario's own key overrides it field by field.
# `swarm-train --backend rllib --hp ppo.lr=1e-4` overrides one value for one run.
#
# Units: RLlib counts sub-environment steps, and every robot of every copy is one
# sub-environment (training/rllib_env.py), so its timesteps are robot-steps, as --timesteps and
# SB3's are; one env step of four_nodes_10 is 10 robot-steps.  The defaults follow ppo.yml
# (SB3): a batch of 5,120 robot-steps, minibatches of 1,280, 10 epochs, the same PPO constants.

default:
  env_runners: 2             # Ray actors that sample in parallel (--env-runners)
  copies_per_runner: 4       # swarm copies stepped as one batch in each runner (--n-envs)
  ppo:                       # PPOConfig.training(...)
    train_batch_size_per_learner: 5120
    minibatch_size: 1280
    num_epochs: 10
    lr: 3.0e-4
    gamma: 0.99              # = reward.shaping_gamma
    lambda_: 0.95
    clip_param: 0.2
    vf_loss_coeff: 0.5
    vf_clip_param: 1000.0    # value clipping off in effect (SB3 does not clip the value loss)
    entropy_coeff: 0.0
    grad_clip: 0.5
    use_kl_loss: false
  model:                     # DefaultModelConfig
    fcnet_hiddens: [64, 64]
    fcnet_activation: tanh
    vf_share_layers: false
  runner:
    rollout_fragment_length: auto
    num_cpus_per_env_runner: 1
  eval:                      # the team evaluation at the end (deterministic actions)
    episodes: 3
    seed: 2000               # the model-selection range 2000-2999 (experiments/seeds.py), apart from the reported test set (10000+)
