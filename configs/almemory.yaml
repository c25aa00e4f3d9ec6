# ALMemory: event driven (no period).
history_size: 100        # occurrences kept per event (getEventHistory)
max_keys: 100000
persist_path: null       # e.g. /var/lib/zenoqi/almemory.msgpack to survive restarts
persist_every_s: 5.0
journal: true            # with persist_path: every answered write journaled first (a kill loses none)
journal_fsync: false     # true: also survives a power cut (about 0.25 ms per write)
