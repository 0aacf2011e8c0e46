#!/bin/bash
# One long granmovie run on a Slurm cluster that goes on past the time limit:
#   sbatch slurm-run.sh SCENE.toml DIR [MORE granmovie run OPTIONS, e.g. --progress-every 600]
# At the limit Slurm sends SIGTERM (a minute early, --signal): the run writes
# its checkpoint and exits 143, and the job queues itself again, which resumes.
# Not --quiet: the job's log (slurm-JOBID.out, not a terminal) gets a progress
# line every --progress-every seconds (default 60) and the run's summary.
#SBATCH --job-name=granmovie-run
#SBATCH --time=24:00:00
#SBATCH --signal=TERM@60
#SBATCH --open-mode=append
srun granmovie run "$1" -o "$2" --resume "${@:3}"
code=$?
[ $code -eq 143 ] && sbatch "$0" "$@"
exit $code
