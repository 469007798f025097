parts:
- wall_s: 952.5
  host: vm
  stopped_utc: '2026-12-25T13:33:21Z'
