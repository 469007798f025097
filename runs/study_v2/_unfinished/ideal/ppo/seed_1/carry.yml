parts:
- wall_s: 2185.0
  host: vm
  stopped_utc: '2026-12-25T17:49:58Z'
