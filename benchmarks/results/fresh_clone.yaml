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
    wall_s: 798.2
    reference_s: 3.17
    in_references: 251.8
    exit_code: 0
    installs: true
    largest_process_mb: 509
    venv_mb: 1135
    commit: 30d2285f40bfb1e9ddf80ada7f64ac18c31d7146
    dirty: false
    created_utc: '2026-12-20T00:57:14Z'
  active:
    wall_s: 552.2
    exit_code: 0
    installs: false
    commit: 37a23e83bcd8dfb738215859ad8bbff81e50dafe
    dirty: false
    created_utc: '2026-12-18T04:02:01Z'
  test:
    wall_s: 142.6
    reference_s: 3.26
    in_references: 43.7
    exit_code: 0
    installs: false
    largest_process_mb: 631
    venv_mb: 1135
    commit: 30d2285f40bfb1e9ddf80ada7f64ac18c31d7146
    dirty: false
    created_utc: '2026-12-20T00:59:44Z'
