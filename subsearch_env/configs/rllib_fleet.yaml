# A fleet on Ray RLlib: multi_search_v0 through RLlib's PettingZoo wrapper, one PPO policy shared
# by every device (`subsearch train --backend rllib --config configs/rllib_fleet.yaml --out
# runs/NAME`; docs/distributed.md). The env section is configs/ppo_multi.yaml's; maps 1:1
# onto agents.rllib_config.RLlibTrainConfig. Counts are decisions of one device.
env:
  scenario: ionian
  devices: [rov, auv, sonar]  # the paper's three selected devices (§7.3)
  n_targets: 2                # two submersibles lost together (paper §6)
  convoy:
    spacing_m: 15.0
    interaction: true
  config:
    decision_interval_s: 120.0
    sub_steps: 4
    action_type: continuous   # the waypoint actions steer through it
    observation:
      coarse_cells: 12
      window_cells: 9
    reward:
      cost_weight_per_kusd: 0.05
      shaping_scale: 10.0
      shaping_gamma: 0.995    # = rllib.gamma
    cloud_particles: 20000
    cloud_seed: 0
    life_support_h: 72.0
rllib:
  actions: waypoint           # each device heads for a point of the belief grid
  net_arch: [128, 128]
  activation: tanh
  learning_rate: 3.0e-4
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  train_batch_size: 6144      # device decisions per iteration
  minibatch_size: 1024
  num_epochs: 5
  iterations: 1300            # ~8 M device decisions
  env_runners: 2
  cpus_per_env_runner: 0.5
  envs_per_env_runner: 4
  rollout_fragment_length: auto
  learners: 0
  cpus_per_learner: 1.0
  gpus_per_learner: 0.0
  seed: 1000000
train:
  checkpoint_every: 25
  keep_checkpoints: 2
  torch_threads: 1
  env_threads: 1
