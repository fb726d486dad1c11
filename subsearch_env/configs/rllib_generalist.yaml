# The generalist on Ray RLlib: one PPO searcher for every sea and device of the scenario
# generator, trained on its `train` instances by env runners on a Ray cluster
# (`subsearch train --backend rllib --config configs/rllib_generalist.yaml --out runs/NAME`;
# docs/distributed.md). Maps 1:1 onto agents.rllib_config.RLlibTrainConfig; the env section is
# the SB3 configs' own. Counts are decisions, times seconds unless named otherwise.
env:
  generator: shipped          # configs/generator.yaml, shipped with the package
  pool_size: 16               # scenes each env holds (agents/rllib_envs.py), drifted in its runner
  pool_refresh: 1             # of them replaced by a new seed every rllib.refresh_every_episodes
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
      shaping_gamma: 0.995    # = rllib.gamma
    cloud_particles: 20000
    cloud_seed: 0
    life_support_h: 72.0
rllib:
  actions: cell               # a cell of the observation to head for (agents/cells.py)
  net_arch: [256, 256]
  activation: tanh
  learning_rate: 1.0e-4
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  train_batch_size: 4096      # decisions per iteration, from all env runners
  minibatch_size: 1024
  num_epochs: 5
  iterations: 1500            # ~6 M decisions
  env_runners: 2              # scale out here: one per spare core of the cluster
  cpus_per_env_runner: 0.5    # fractions: a 2-core machine holds the driver, learner and 2 runners
  envs_per_env_runner: 4
  refresh_every_episodes: 256 # per env: a drift costs ~1 s of CPU, some fifty episodes
  rollout_fragment_length: auto
  learners: 0                 # 0: the learner runs in the driver; >0: learner actors (GPUs)
  cpus_per_learner: 1.0
  gpus_per_learner: 0.0
  seed: 1000000               # train instances and episodes from here: clear of every suite
train:
  checkpoint_every: 25        # iterations
  keep_checkpoints: 2
  torch_threads: 1
  env_threads: 1
