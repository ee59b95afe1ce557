"""omniumi_learn: diffusion policies trained on the twin's demonstrations (Debian's python3-torch,
CPU). `scripts/learn --help` lists the commands; docs/learning.md describes the model."""
