"""Suite-wide settings: one torch thread, as the training config and ``subsearch evaluate`` run.

A test that trains or evaluates a network would otherwise run torch's thread pool against
numba's on the same cores, and how fast depended on which test had set the threads before.
"""

import torch

torch.set_num_threads(1)
