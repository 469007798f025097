parts:
- wall_s: 2100.1
  host: vm
  stopped_utc: '2026-12-25T10:35:03Z'
