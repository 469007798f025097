parts:
- wall_s: 3600.0
  host: vm
  stopped_utc: '2026-12-25T17:43:42Z'
