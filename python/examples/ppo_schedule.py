"""Stable-Baselines3 PPO on ``surveil/Schedule-v0``: trained on both of the
article's layouts at once (one env each), then judged on the held-out seeds
of ``baselines.py`` against composite and age-seeking flown from the same
starts. Writes the section "PPO" of docs/LEARNING.md:

    pip install './python[all,rl]'    # stable-baselines3 and torch (about 5.7 GB)
    python python/examples/ppo_schedule.py --markdown docs/LEARNING.md [--timesteps 180000]

The env is the default one: ``Discrete(12)`` actions, the flat Box
observation, the age-integral reward, ``min_leg_s`` legs, starts drawn from
the seed. SB3's own ``check_env`` runs on it first.
"""

from __future__ import annotations

import argparse
import datetime
import sys
import time
from pathlib import Path

import numpy as np

from baselines import HELD_OUT, LAYOUTS, METRICS, cell, episode, scheme_run, write_section
from surveil.envs.schedule import ScheduleEnv

HEADING = "## PPO"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--markdown", type=Path, help="write the section into this file (docs/LEARNING.md)")
    ap.add_argument("--timesteps", type=int, default=180_000, help="PPO's environment steps (default 180,000: about 13 minutes on 2 cores)")
    ap.add_argument("--seeds", type=int, default=10, help="held-out seeds per layout (default 10)")
    ap.add_argument("--save", type=Path, help="save the trained model here (.zip)")
    args = ap.parse_args()
    if args.timesteps < 256 or args.seeds < 2:
        ap.error("--timesteps from 256, --seeds from 2")
    try:
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.env_checker import check_env
        from stable_baselines3.common.monitor import Monitor
        from stable_baselines3.common.vec_env import DummyVecEnv
    except ImportError:
        sys.exit("this example needs stable-baselines3 and torch: pip install './python[all,rl]'")
    torch.set_num_threads(1)
    check_env(ScheduleEnv(), warn=True)
    t0 = time.time()
    envs = DummyVecEnv([lambda layout=layout: Monitor(ScheduleEnv(scenario=layout)) for layout in LAYOUTS])
    envs.seed(0)
    model = PPO("MlpPolicy", envs, n_steps=512, batch_size=128, gamma=0.99, seed=0, verbose=0, device="cpu")
    model.learn(total_timesteps=args.timesteps, progress_bar=False)
    trained = time.time() - t0
    if args.save:
        model.save(args.save)

    def policy(obs):
        return int(model.predict(obs, deterministic=True)[0])

    held = [HELD_OUT + s for s in range(1, args.seeds + 1)]
    lines = [
        HEADING,
        "",
        f"Written by `python python/examples/ppo_schedule.py --markdown docs/LEARNING.md` on "
        f"{datetime.date.today().isoformat()}: PPO (Stable-Baselines3, `MlpPolicy`, n_steps 512, "
        f"batch 128, γ = 0.99, seed 0) for {args.timesteps:,} environment steps on both layouts, "
        f"{trained / 60:.1f} min of training on this machine (torch on one thread). Judged on the "
        f"held-out seeds {held[0]}–{held[-1]}, deterministic actions. Mean ± sd over the seeds.",
        "",
    ]
    verdicts = []
    for layout in LAYOUTS:
        env = ScheduleEnv(scenario=layout)
        runs = {
            "composite": [scheme_run(env, s, "composite") for s in held],
            "age-seeking": [scheme_run(env, s, "age-seeking") for s in held],
            "PPO": [episode(env, s, policy) for s in held],
        }
        lines += [f"### {layout}", "", "| policy | " + " | ".join(m[1] for m in METRICS) + " |",
                  "|---|" + "---:|" * len(METRICS)]
        for name, ms in runs.items():
            lines.append(f"| {name} | " + " | ".join(cell([m[k] for m in ms], f) for k, _, f in METRICS) + " |")
        lines.append("")
        ages = {name: [m["age_mean_time_avg_s"] for m in ms] for name, ms in runs.items()}
        age = {name: np.mean(v) for name, v in ages.items()}
        for other in ("composite", "age-seeking"):
            word = "beats" if age["PPO"] < age[other] else "does not beat"
            # A difference smaller than either's spread over the seeds is said to be.
            spread = max(np.std(ages["PPO"], ddof=1), np.std(ages[other], ddof=1))
            close = ", within one sd" if abs(age["PPO"] - age[other]) < spread else ""
            verdicts.append(
                f"{layout}: PPO {word} {other} ({age['PPO']:.0f} s against {age[other]:.0f} s{close})"
            )
    lines += ["By the time-averaged mean age on the held-out seeds: " + "; ".join(verdicts) + ".", ""]
    section = "\n".join(lines)
    print(section)
    print(f"{(time.time() - t0) / 60:.1f} min in all", file=sys.stderr)
    if args.markdown:
        write_section(args.markdown, HEADING, section)


if __name__ == "__main__":
    main()
