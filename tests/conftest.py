"""Suite-wide settings: one torch thread, as the training config and ``subsearch evaluate`` run;
the cloud cache in a folder of the session's own.

A test that trains or evaluates a network would otherwise run torch's thread pool against
numba's on the same cores, and how fast depended on which test had set the threads before.
The clouds the tests drift go to a temporary cache, never the user's (``drift.cache``).
"""

import os
import tempfile

import torch

torch.set_num_threads(1)

_CLOUD_CACHE = tempfile.TemporaryDirectory(prefix="subsearch-test-cache-")
os.environ["SUBSEARCH_CACHE_DIR"] = _CLOUD_CACHE.name
