#!/usr/bin/python3
"""Same experiments but rendering into an OSMESA_BGRA buffer (PIPE_FORMAT_B8G8R8A8_UNORM),
which makes llvmpipe eligible for its 'linear' rasterizer/sampler path."""
import os, run_pquads, run_persp
from model import *
os.environ["TP_BGRA"] = "1"  # texprobe then renders into an OSMESA_BGRA buffer
run_pquads.run(GL_RGBA, GL_LINEAR, GL_REPEAT, GL_MODULATE, 'random', 4, 4)
run_pquads.run(GL_RGBA, GL_NEAREST, GL_REPEAT, GL_REPLACE, 'white', 4, 4)
run_persp.run(GL_LINEAR, GL_REPEAT, GL_MODULATE, 64, 64)
run_persp.run(GL_LINEAR, GL_CLAMP_TO_EDGE, GL_REPLACE, 64, 64)
run_persp.run(GL_NEAREST, GL_REPEAT, GL_REPLACE, 64, 64)
