# Shared-policy PPO of the fleet on multi_search_v0: one SB3 policy drives every device.
# `subsearch train --config configs/ppo_multi.yaml --out runs/NAME` (env.devices set: the
# multi-device vector env; held-out evaluation by team: success = all found).
# The sections are those of agents.config.TrainConfig (ppo_ionian.yaml); env adds the fleet,
# the number of lost submersibles and their convoy (subsearch_env.envs.multi_env). Counts are
# env steps (decisions per episode), times seconds unless named otherwise.
env:
  scenario: ionian            # shipped scenario name or a YAML path
  devices: [rov, auv, sonar]  # the paper's three selected devices (§7.3); any catalogue mix
  n_targets: 2                # two submersibles lost together (paper §6)
  convoy:
    spacing_m: 15.0           # in line astern, about two hull lengths between centres
    interaction: true         # the added-mass coupling of eqs 19-23
  config:                     # the env's own config (subsearch_env.envs.EnvConfig, no device)
    decision_interval_s: 120.0
    sub_steps: 4
    action_type: continuous   # the waypoint actions below steer through it
    observation:
      coarse_cells: 12
      window_cells: 9
    reward:
      cost_weight_per_kusd: 0.05
      shaping_scale: 10.0     # potential 10 h x POS: a look's found probability pays at once
      shaping_gamma: 0.995    # = ppo.gamma, so the shaping leaves the optimal policy unchanged
    cloud_particles: 20000
    cloud_seed: 0
    life_support_h: 72.0
ppo:
  actions: waypoint           # each device heads for a point of the belief grid (agents/train.py)
  policy: MlpPolicy
  net_arch: [128, 128]
  activation: tanh
  n_envs: 32                  # episodes; SB3 sees n_envs x 3 devices = 96 envs
  n_steps: 256                # 24,576 device decisions per rollout
  batch_size: 2048
  n_epochs: 5
  learning_rate: 3.0e-4
  learning_rate_final: null
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  total_timesteps: 8000000    # device decisions
  pretrain_steps: 0           # cloning greedy is single-device (agents/pretrain.py)
  seed: 1000000               # training seeds start here, clear of the evaluation's
  device: cpu
train:
  checkpoint_every_steps: 500000
  keep_checkpoints: 2
  eval_every_steps: 500000
  eval_episodes: 128
  eval_seed: 500000           # held out: neither training's nor `subsearch evaluate`'s seeds
  torch_threads: 1            # one each: robust on a shared 2-core machine
  env_threads: 1
