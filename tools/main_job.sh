#!/usr/bin/env bash
# The project's main job on the embedded default, run by `bash setup.sh run`.
set -euo pipefail
build_dir=$1
echo "3dSSL: built in $build_dir."
echo "3dSSL: the learner, the stand-in server and the agent have not landed yet, so there is no"
echo "3dSSL: training run or match to start; 'bash setup.sh test' runs what exists."
