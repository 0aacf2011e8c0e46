#!/bin/bash
# One long granmovie run on a Slurm cluster that goes on past the time limit:
#   sbatch slurm-run.sh SCENE.toml DIR
# At the limit Slurm sends SIGTERM (a minute early, --signal): the run writes
# its checkpoint and exits 143, and the job queues itself again, which resumes.
#SBATCH --job-name=granmovie-run
#SBATCH --time=24:00:00
#SBATCH --signal=TERM@60
#SBATCH --open-mode=append
srun granmovie run "$1" -o "$2" --resume --quiet
code=$?
[ $code -eq 143 ] && sbatch "$0" "$1" "$2"
exit $code
