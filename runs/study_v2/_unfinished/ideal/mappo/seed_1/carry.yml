parts:
- wall_s: 952.5
  host: vm
  stopped_utc: '2026-12-25T13:33:21Z'
- wall_s: 3600.0
  host: vm
  stopped_utc: '2026-12-25T17:02:34Z'
