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
    wall_s: 605.1
    reference_s: 3.63
    in_references: 166.7
    exit_code: 0
    installs: true
    largest_process_mb: 513
    venv_mb: 1135
    commit: 7d75acd583f1f8638fc09b31f00144a9f42d6c2a
    dirty: false
    created_utc: '2026-12-20T04:31:56Z'
  active:
    wall_s: 552.2
    exit_code: 0
    installs: false
    commit: 37a23e83bcd8dfb738215859ad8bbff81e50dafe
    dirty: false
    created_utc: '2026-12-18T04:02:01Z'
  test:
    wall_s: 186.0
    reference_s: 3.62
    in_references: 51.4
    exit_code: 0
    installs: false
    largest_process_mb: 622
    venv_mb: 1135
    commit: 7d75acd583f1f8638fc09b31f00144a9f42d6c2a
    dirty: false
    created_utc: '2026-12-20T04:35:10Z'
