parts:
- wall_s: 3961.2
  host: vm
  stopped_utc: '2026-12-25T17:49:44Z'
