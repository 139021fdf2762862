machine:
  os: Linux 6.18.44-fc-v3296
  cpu: AMD EPYC
  cores: 2
  memory_gb: 23.5
  python: 3.11.7
  make: GNU Make 4.3
note: each target in a fresh clone, in the order given to one run of this script;
  `installs` marks the first, whose time includes creating the virtual environment
  and installing jattn
targets:
  all:
    wall_s: 482.7
    reference_s: 4.09
    in_references: 118.0
    exit_code: 0
    installs: true
    largest_process_mb: 506
    venv_mb: 1135
    commit: 95d9b660f7325e6a98ce4aec599b05cbbec19bea
    dirty: false
    created_utc: '2026-12-20T02:13:37Z'
  active:
    wall_s: 552.2
    exit_code: 0
    installs: false
    commit: 37a23e83bcd8dfb738215859ad8bbff81e50dafe
    dirty: false
    created_utc: '2026-12-18T04:02:01Z'
  test:
    wall_s: 226.2
    reference_s: 4.29
    in_references: 52.7
    exit_code: 0
    installs: true
    largest_process_mb: 651
    venv_mb: 1135
    commit: 279bf67c66f82491d3a50c156049289780cf3290
    dirty: false
    created_utc: '2026-12-20T01:48:21Z'
