# The generalist: one PPO searcher for every sea and device of the scenario generator, trained
# on its `train` instances (`subsearch train --config configs/ppo_generalist.yaml --out
# runs/generalist`). Maps 1:1 onto agents.config.TrainConfig. Counts are decisions.
env:
  generator: shipped          # configs/generator.yaml, shipped with the package
  pool_size: 256              # pre-drifted scenes the episodes draw from (agents/scene_pool.py)
  pool_refresh: 2             # scenes replaced after each rollout, drifted in the background
  config:
    decision_interval_s: 120.0
    sub_steps: 4
    action_type: continuous   # the cell actions steer through it
    observation:
      coarse_cells: 12
      window_cells: 9
      device_traits: true     # SubSearch-v1: the device's speed, swath, turn, p_d, scale, clock
    reward:
      cost_weight_per_kusd: 0.05
      shaping_scale: 10.0
      shaping_gamma: 0.995
    cloud_particles: 20000
    cloud_seed: 0
    life_support_h: 72.0
ppo:
  actions: cell
  policy: MlpPolicy
  net_arch: [256, 256]
  activation: tanh
  n_envs: 64
  n_steps: 256
  batch_size: 2048
  n_epochs: 5
  learning_rate: 1.0e-4
  learning_rate_final: 2.0e-5
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  total_timesteps: 6000000
  pretrain_steps: 65536
  pretrain_rounds: 4
  pretrain_epochs: 10
  teacher: greedy             # DAgger from greedy: its clone is closer (val 1.186 vs 1.310)
  seed: 1000000               # train instances and episodes from here: clear of every suite
  device: cpu
train:
  checkpoint_every_steps: 500000
  keep_checkpoints: 2
  eval_every_steps: 1000000
  val_suite: val              # the checkpoint is chosen on val (agents/suite_eval.py)
  val_episodes: 4
  torch_threads: 1
  env_threads: 1
