machine:
  os: Linux 6.18.44-fc-v2836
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
    wall_s: 1234.6
    exit_code: 0
    installs: true
    commit: 37a23e83bcd8dfb738215859ad8bbff81e50dafe
    dirty: false
    created_utc: '2026-12-18T04:02:01Z'
  active:
    wall_s: 552.2
    exit_code: 0
    installs: false
    commit: 37a23e83bcd8dfb738215859ad8bbff81e50dafe
    dirty: false
    created_utc: '2026-12-18T04:02:01Z'
  test:
    wall_s: 408.3
    exit_code: 0
    installs: true
    largest_process_mb: 535
    venv_mb: 932
    commit: a96198f75a3a8eca977549d53ed0e3413053aa4f
    dirty: false
    created_utc: '2026-12-18T04:57:39Z'
