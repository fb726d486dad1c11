# PPO training of the ROV searcher on the default Ionian scenario: `subsearch train`.
# Maps 1:1 onto agents.config.TrainConfig; unknown keys are errors. Counts are env steps
# (decisions), times seconds unless named otherwise. Fits a 2-core CPU in under 20 minutes.
env:
  scenario: ionian            # shipped scenario name or a YAML path
  config:                     # SubSearch-v0's own config (subsearch_env.envs.EnvConfig)
    device: rov
    decision_interval_s: 120.0  # 90 m of ROV track per decision; the env's default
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
  actions: cell               # head for a cell of the observation's window or map (agents/cells.py)
  policy: MlpPolicy
  net_arch: [128, 128]        # separate policy and value MLPs
  activation: tanh
  n_envs: 64
  n_steps: 256                # 16,384 decisions per rollout
  batch_size: 2048
  n_epochs: 5
  learning_rate: 1.0e-4       # gentle: PPO refines the cloned policy rather than replaces it
  learning_rate_final: 5.5e-5   # linear anneal (the first half of 1e-4 -> 1e-5 over 10 M)
  gamma: 0.995                # 200-decision (6.7 h) horizon: a 12 h ROV dive is 360 decisions
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  total_timesteps: 5000000    # ~10 min at ~9,000 steps/s, after ~2.5 min of cloning
  pretrain_steps: 65536       # DAgger from the greedy search (agents/pretrain.py): decisions a round
  pretrain_rounds: 4
  pretrain_epochs: 10
  seed: 1000000               # training seeds start here, clear of `subsearch evaluate`'s
  device: cpu
train:
  checkpoint_every_steps: 500000
  keep_checkpoints: 2
  eval_every_steps: 500000
  eval_episodes: 256
  eval_seed: 500000           # held out: neither training's nor `subsearch evaluate`'s seeds
  torch_threads: 1            # one each: robust on a shared 2-core machine
  env_threads: 1
