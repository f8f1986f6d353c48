"""`shelfbot campaign`: the success rate of a task under a store's spread of poses and friction.

- `spread`          how far the drawn truths may lie from the task's beliefs
- `variation`       one seeded draw of that spread for a task, applied through the config models
- `variation_file`  a trial's variation read back from campaign.json (`--variation FILE#trial-N`)
- `trial`           one variation run by `run_task` in its own run folder
- `wilson`          the 95 % Wilson score interval of a success rate
- `campaign`        the trials in parallel: worker processes here, or a Ray cluster (`ray_pool`)
- `campaign_report` campaign.json and the summary table
- `progress_bar`    the progress on stderr while it runs
"""
