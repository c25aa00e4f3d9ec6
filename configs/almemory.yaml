# ALMemory: event driven (no period).
history_size: 100        # occurrences kept per event (getEventHistory)
max_keys: 100000
persist_path: null       # e.g. /var/lib/zenoqi/almemory.msgpack to survive restarts
persist_every_s: 5.0
