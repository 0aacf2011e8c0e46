#!/bin/bash
# A granmovie sweep on a Slurm cluster, through MPI: sbatch slurm-sweep.sh SWEEP.toml DIR
# DIR must be on a file system every node sees. Rank 0 hands out the runs;
# the other ranks make them. Stopped at the time limit, the job queues itself
# again, and the sweep goes on where it stopped (complete runs are kept); its
# log (slurm-JOBID.out) is appended to, so each requeue's output follows the last.
#SBATCH --job-name=granmovie-sweep
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=32
#SBATCH --time=04:00:00
#SBATCH --signal=TERM@120
#SBATCH --requeue
#SBATCH --open-mode=append
srun granmovie sweep "$1" -o "$2"
code=$?
[ $code -eq 143 ] && scontrol requeue "$SLURM_JOB_ID"
exit $code
