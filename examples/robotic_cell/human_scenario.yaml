# The values the figure-4.18 cell leaves symbolic (lengths in m, speeds in m/s, times in s).
parameters:
  Worker: {HomePos: 0, vDes: 0.5, vBack: -0.5, vmax: 0.5, a: 0.25, dangerPos: 2.0}
requests:
  Worker:
    go_to_pos: [{destPos: 4.0}]
    release_request: [{homePos: 0}]
durations:
  Human: {entered: 3.0, work_done: 6.0, left: 2.0}
