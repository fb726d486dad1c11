# The fleet generalist: one PPO policy shared by every device of the generator's fleets (1-3
# heterogeneous devices for 1-3 lost submersibles per episode), trained on its `train` fleet
# instances (`subsearch train --config configs/ppo_generalist_fleet.yaml --out
# runs/generalist_fleet`). Maps 1:1 onto agents.config.TrainConfig. Counts are decisions of
# one device (an episode of A devices counts A a step).
env:
  generator: shipped          # configs/generator.yaml, shipped with the package
  fleet: true                 # its fleet instances; the rows take fleet sizes 1, 2, 3 in turn
  pool_size: 96               # pre-drifted scenes the episodes draw from (agents/scene_pool.py)
  pool_refresh: 2             # scenes replaced after each rollout, drifted in the background
  config:
    decision_interval_s: 120.0
    sub_steps: 4
    action_type: continuous   # the cell actions steer through it
    observation:
      coarse_cells: 12
      window_cells: 9
      device_traits: true     # each device's own speed, swath, turn, p_d, scale, clock
      teammate_slots: 2       # teammates as (x, y, present): one observation for every size
    reward:
      cost_weight_per_kusd: 0.05
      shaping_scale: 10.0
      shaping_gamma: 0.995
    cloud_particles: 10000     # the convoy drift is the cost: half the benchmark's
    cloud_seed: 0
    life_support_h: 72.0
ppo:
  actions: cell
  policy: MlpPolicy
  net_arch: [256, 256]
  activation: tanh
  n_envs: 24                  # episodes: 8 of each fleet size, 48 device slots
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
  total_timesteps: 3000000
  pretrain_steps: 24576
  pretrain_rounds: 4
  pretrain_epochs: 10
  teacher: planner            # DAgger from planner_partition: each device on its share
  seed: 1000000               # train instances and episodes from here: clear of every suite
  device: cpu
train:
  checkpoint_every_steps: 500000
  keep_checkpoints: 2
  eval_every_steps: 500000
  val_suite: val-fleet        # the checkpoint is chosen on val-fleet, never on test-fleet
  val_episodes: 2
  torch_threads: 1
  env_threads: 1
