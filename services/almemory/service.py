"""ALMemory: NAOqi's shared memory over Zenoh.

- a store of the latest value and timestamp of every key (:class:`~zenoqi.shared_memory.store.KeyStore`);
- the DCM sensor frame ingested as individual keys;
- events: declared, raised (by RPC or by any process publishing on ``event/<name>``),
  recorded with a bounded history, delivered to subscribers through Zenoh;
- data keys that a client subscribed to are forwarded on ``event/<key>`` when they change;
- wildcard reads through the ``data/**`` queryable, and writes by a put on ``data/<key>``.
"""
from __future__ import annotations

import logging
import math
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any

import zenoh
from pydantic import Field

from zenoqi.shared_memory import keys as K
from zenoqi.shared_memory.codec import CodecError, decode, encode, type_name
from zenoqi.shared_memory.errors import BadArgumentsError
from zenoqi.shared_memory.frame import FrameJudge, FrameReader, UnknownSchema, follow_schemas
from zenoqi.shared_memory.store import KeyStore
from zenoqi.shared_memory.zconf import is_concrete, refuse_wide

from ..runtime.config import ServiceConfig
from ..runtime.rpc import rpc
from ..runtime.shell import Context, Service
from . import journal as wal

log = logging.getLogger("zenoqi.almemory")

KEY_ADDED, KEY_REMOVED = K.EV_KEY_ADDED, K.EV_KEY_REMOVED
LAST_ERROR, FRAMES_REFUSED = K.ALMEMORY_LAST_ERROR, K.ALMEMORY_FRAMES_REFUSED
#: the DCM's clock as ALMemory holds it, which a restarted DCM goes on from: written from the
#: believed frames alone (an operator's insertData("DCM/Time", ...) while the DCM was down set it)
CLOCK_KEYS = frozenset({K.DCM_CYCLE, K.DCM_TIME})


class ALMemoryConfig(ServiceConfig):
    history_size: int = Field(default=100, ge=1, le=100000)
    max_keys: int = Field(default=100000, ge=1)
    #: where the store is persisted (None: not persisted)
    persist_path: str | None = None
    persist_every_s: float = Field(default=5.0, gt=0)
    #: with persist_path: journal every acknowledged write (journal.py), so a kill loses none
    journal: bool = True
    #: and fsync each journal write (survives a power cut too; slower)
    journal_fsync: bool = False


class ALMemory(Service[ALMemoryConfig]):
    name = "ALMemory"
    config_model = ALMemoryConfig
    default_config = "almemory.yaml"
    not_served = {
        **dict.fromkeys(("getDataPtr", "getIntPtr", "getFloatPtr"),
                        "a pointer into the local process's memory: meaningless across Zenoh"),
        "addMapping": "NAOqi 2's bridge from a qi service's signal to an ALMemory event: zenoqi's services have no "
                      "qi signals; each raises its ALMemory events itself",
        "getExtractorEvent": "NAOqi's extractor modules (vision, audio) are not part of zenoqi",
        "unregisterModuleReference": "NAOqi's module lifetime bookkeeping; a zenoqi client holds no module reference",
    }

    def __init__(self, config: ALMemoryConfig, stack, config_dir=None) -> None:
        super().__init__(config, stack, config_dir)
        self.store = KeyStore(history_size=config.history_size)
        self._subscribers: Counter[str] = Counter()
        self._descriptions: dict[str, str] = {}
        self._keyexprs: dict[str, zenoh.KeyExpr | None] = {}
        self._decl: list = []
        self._persist_timer: threading.Timer | None = None
        self._stopping = False
        self.journal: wal.Journal | None = None
        #: the DCM's frames, packed with a key schema (shared_memory/frame.py)
        self.frames = FrameReader()
        #: whether a frame is believed (shared_memory/frame.py): a forged cycle or a NaN is refused
        self.judge = FrameJudge()
        self._refusal_said = 0.0

    # -- shell hooks ---------------------------------------------------------------------
    def start(self, ctx: Context) -> None:
        super().start(ctx)
        k = ctx.keys
        self._load()
        for ev in (KEY_ADDED, KEY_REMOVED):
            self.store.declare_event(ev)
        z = ctx.z
        remote = zenoh.Locality.REMOTE
        self._decl += [
            follow_schemas(z, k.frame_schema(), self.frames),
            z.declare_subscriber(k.sensors(), self._on_frame_sample),
            z.declare_subscriber(k.insert(), self._on_insert_sample),
            z.declare_subscriber(k.event("**"), self._on_event_sample, allowed_origin=remote),
            z.declare_subscriber(k.data("**"), self._on_put_sample, allowed_origin=remote),
            z.declare_queryable(k.data("**"), self._on_data_query),
        ]
        self._schedule_persist()

    def stop(self) -> None:
        self._stopping = True
        if self._persist_timer is not None:
            self._persist_timer.cancel()
        for d in self._decl:
            try:
                d.undeclare()
            except Exception:
                pass
        self._save()
        if self.journal is not None:
            self.journal.close()

    # -- persistence ---------------------------------------------------------------------
    def _load(self) -> None:
        path = self.config.persist_path
        if not path:
            return
        if Path(path).exists():
            try:
                with self.store.lock:
                    self.store.restore(decode(Path(path).read_bytes(), 1 << 30))
                log.info("restored %d keys from %s", len(self.store), path)
            except (CodecError, ValueError, OSError, TypeError, IndexError) as exc:
                log.error("could not restore %s: %s (starting empty)", path, exc)
        if self.config.journal:
            jpath = path + ".journal"
            records, torn = wal.read(jpath)
            with self.store.lock:
                applied = wal.replay(self.store, records)
            if records or torn:
                log.info("replayed %d journal records from %s%s", applied, jpath,
                         f" ({torn} bytes of a write cut short by the end left out)" if torn else "")
            self.journal = wal.Journal(jpath, fsync=self.config.journal_fsync)
            self._save()  # compacted at once: the journal starts empty

    def _save(self) -> None:
        path = self.config.persist_path
        if not path:
            return
        with self.store.lock:  # no write lands between the snapshot and the journal's truncation
            blob = encode(self.store.snapshot())
            tmp = Path(path + ".tmp")
            tmp.write_bytes(blob)
            tmp.replace(path)  # atomic: a crash never leaves a half-written file
            if self.journal is not None:
                self.journal.truncate()

    def _log(self, *record: Any) -> None:
        """Journal an acknowledged write (the caller holds the store's lock)."""
        if self.journal is not None:
            self.journal.append(*record)

    def _schedule_persist(self) -> None:
        if not self.config.persist_path or self._stopping:
            return
        def tick() -> None:
            try:
                self._save()
            except OSError as exc:
                log.error("persist failed: %s", exc)
            self._schedule_persist()
        self._persist_timer = threading.Timer(self.config.persist_every_s, tick)
        self._persist_timer.daemon = True
        self._persist_timer.start()

    # -- internal writes -----------------------------------------------------------------
    def _publish_event(self, name: str, value: Any) -> None:
        if self.started and self._keyexpr(name) is not None:
            self.ctx.z.put(self.ctx.keys.event(name), encode(value))

    def _keyexpr(self, key: str) -> zenoh.KeyExpr | None:
        """The Zenoh key of a NAOqi key, or None when the name is not a valid key expression."""
        if key not in self._keyexprs:
            try:
                self._keyexprs[key] = zenoh.KeyExpr(self.ctx.keys.data(key))
            except Exception:
                self._keyexprs[key] = None
        return self._keyexprs[key]

    def _write(self, pairs: list[tuple[str, Any]], ts: float | None = None, journal: bool = False,
               frame: bool = False) -> None:
        """Insert pairs atomically, then tell subscribers (KeyAdded, forwarded changes);
        ``journal``: an acknowledged write (an RPC's), journaled before it returns; ``frame``: a
        believed sensor frame's, the only writer of the DCM's clock keys."""
        if not frame and (clock := sorted(CLOCK_KEYS.intersection(k for k, _ in pairs))):
            raise BadArgumentsError(f"{', '.join(clock)}: the DCM's clock, written from its sensor frames alone")
        with self.store.lock:
            if len(self.store) + len(pairs) > self.config.max_keys:
                new = sum(1 for k, _ in pairs if k not in self.store)
                if len(self.store) + new > self.config.max_keys:
                    raise BadArgumentsError(f"ALMemory is full ({self.config.max_keys} keys)")
            ts = self.store.clock() if ts is None else ts
            added = self.store.insert_many(pairs, ts)
            if journal:
                self._log("i", [[k, v] for k, v in pairs], ts)
            watched = [(k, v) for k, v in pairs if self._subscribers[k]] if self._subscribers else []
            for k in added:
                self.store.raise_event(KEY_ADDED, k)
        for k in added:
            self._publish_event(KEY_ADDED, k)
        for k, v in watched:
            self._publish_event(k, v)

    def _bad_input(self, what: str, exc: Exception) -> None:
        msg = f"{what}: {exc}"
        log.warning(msg)
        with self.store.lock:
            self.store.insert(LAST_ERROR, msg)

    def _on_frame_sample(self, sample: zenoh.Sample) -> None:
        try:
            if why := refuse_wide(str(sample.key_expr), self.ctx.keys.sensors()):
                raise ValueError(why)
            frame = self.frames.read(decode(sample.payload.to_bytes(), self.config.max_payload_bytes))
            verdict = self.judge.judge(frame)
            if verdict == "again":
                return
            if verdict is not None:
                self._refused_frame(verdict)
                return
            pairs = list(frame["values"].items())
            self._write(pairs)
            self._write([(K.DCM_CYCLE, frame.get("cycle")), (K.DCM_TIME, frame.get("time"))], frame=True)
        except UnknownSchema:
            return  # just started: the schema has been asked for
        except Exception as exc:  # not a frame at all: refused and counted the same way
            self.judge.refused += 1
            self.judge.last_refusal = str(exc)
            self._refused_frame(str(exc))

    def _refused_frame(self, why: str) -> None:
        """Said in ALMemory/LastError and the log at most once a second; every one counted
        (``ALMemory/FramesRefused``)."""
        now = time.monotonic()
        with self.store.lock:
            self.store.insert(FRAMES_REFUSED, self.judge.refused)
        if now - self._refusal_said >= 1.0:
            self._refusal_said = now
            self._bad_input(f"sensor frame refused ({self.judge.refused} so far)", ValueError(why))

    def _on_insert_sample(self, sample: zenoh.Sample) -> None:
        if why := refuse_wide(str(sample.key_expr), self.ctx.keys.insert()):  # nao/*/insert reached it before
            self._bad_input("insert rejected", ValueError(why))
            return
        try:
            values = decode(sample.payload.to_bytes(), self.config.max_payload_bytes)
            if not isinstance(values, dict):
                raise TypeError(f"insert payload must be a map of key -> value, got {type_name(values)}")
            self._write(list(values.items()))
        except Exception as exc:
            self._bad_input("insert rejected", exc)

    def _on_put_sample(self, sample: zenoh.Sample) -> None:
        key = self.ctx.keys.strip_data(str(sample.key_expr))
        try:
            if why := refuse_wide(str(sample.key_expr)):
                raise ValueError(why)
            if sample.kind == zenoh.SampleKind.DELETE:
                self.removeData(key)
                return
            self._write([(key, decode(sample.payload.to_bytes(), self.config.max_payload_bytes))])
        except Exception as exc:
            self._bad_input(f"put on {key!r} rejected", exc)

    def _on_event_sample(self, sample: zenoh.Sample) -> None:
        name = self.ctx.keys.strip_event(str(sample.key_expr))
        try:
            if why := refuse_wide(str(sample.key_expr)):
                raise CodecError(why)
            value = decode(sample.payload.to_bytes(), self.config.max_payload_bytes)
        except CodecError as exc:
            self._bad_input(f"event {name!r} rejected", exc)
            return
        with self.store.lock:
            self.store.raise_event(name, value)

    def _on_data_query(self, query: zenoh.Query) -> None:
        qk = query.key_expr
        key = self.ctx.keys.strip_data(str(qk))
        if is_concrete(str(qk)) and self._keyexpr(key) is not None:  # one key (getData): a lookup
            with self.store.lock:
                found = key in self.store
                value = self.store.get(key) if found else None
            try:
                if found:
                    query.reply(qk, encode(value))
            except CodecError:
                pass
            query.drop()
            return
        with self.store.lock:
            items = [(k, e.value) for k, e in self.store.items()]
        for key, value in items:
            ke = self._keyexpr(key)
            if ke is not None and ke.intersects(qk):
                try:
                    query.reply(ke, encode(value))
                except CodecError:
                    pass
        query.drop()

    # -- NAOqi API -----------------------------------------------------------------------
    @rpc
    def getData(self, key: str) -> Any:
        """The value of ``key``; an error naming the key when it does not exist."""
        with self.store.lock:
            return self.store.get(key)

    @rpc
    def getListData(self, keys: list[str]) -> list[Any]:
        with self.store.lock:
            return self.store.get_many(keys)

    @rpc
    def getDataList(self, filter: str) -> list[str]:
        """Keys whose name contains ``filter``."""
        with self.store.lock:
            return sorted(k for k in self.store.keys() if filter in k)

    @rpc
    def getDataListName(self) -> list[str]:
        with self.store.lock:
            return sorted(self.store.keys())

    @rpc
    def insertData(self, key: str, value: Any) -> None:
        self._write([(key, value)], journal=True)

    @rpc
    def insertListData(self, list: list[list[Any]]) -> None:
        """``[[key, value], ...]``: all inserted or, on any bad pair, none."""
        pairs = []
        for i, item in enumerate(list):
            if len(item) != 2 or not isinstance(item[0], str):
                raise BadArgumentsError(f"insertListData: item {i} must be [key, value], got {item!r:.80}")
            pairs.append((item[0], item[1]))
        self._write(pairs, journal=True)

    @rpc
    def removeData(self, key: str) -> None:
        if key in CLOCK_KEYS:
            raise BadArgumentsError(f"{key}: the DCM's clock, written from its sensor frames alone")
        with self.store.lock:
            self.store.remove(key)
            self._log("r", key)
            self.store.raise_event(KEY_REMOVED, key)
        self._keyexprs.pop(key, None)
        self._publish_event(KEY_REMOVED, key)

    @rpc
    def declareEvent(self, name: str) -> None:
        with self.store.lock:
            new = self.store.declare_event(name)
            self._log("d", name)
            if new:
                self.store.raise_event(KEY_ADDED, name)
        if new:
            self._publish_event(KEY_ADDED, name)

    @rpc
    def removeEvent(self, name: str) -> None:
        """Forget an event (NAOqi: its subscribers stop hearing of it)."""
        with self.store.lock:
            self.store.remove_event(name)
            self._log("x", name)
            self._subscribers.pop(name, None)
            self._descriptions.pop(name, None)
            self.store.raise_event(KEY_REMOVED, name)
        self._publish_event(KEY_REMOVED, name)

    @rpc
    def removeMicroEvent(self, name: str) -> None:
        self.removeEvent(name)

    @rpc
    def raiseEvent(self, name: str, value: Any) -> None:
        with self.store.lock:
            self.store.raise_event(name, value)
            self._log("e", name, value)
        self._publish_event(name, value)

    @rpc
    def raiseMicroEvent(self, name: str, value: Any) -> None:
        self.raiseEvent(name, value)

    @rpc
    def subscribeToEvent(self, name: str, callbackModule: str, callbackMethod: str = "") -> None:
        """Register interest: data keys are then forwarded to ``event/<name>`` on change."""
        KeyStore.check_key(name)
        with self.store.lock:
            self._subscribers[name] += 1

    @rpc
    def subscribeToMicroEvent(self, name: str, callbackModule: str, callbackMessage: str = "",
                              callbackMethod: str = "") -> None:
        self.subscribeToEvent(name, callbackModule, callbackMethod)

    @rpc
    def unsubscribeToEvent(self, name: str, callbackModule: str) -> None:
        with self.store.lock:
            if self._subscribers[name] <= 0:
                raise BadArgumentsError(f"no subscription to {name!r}")
            self._subscribers[name] -= 1
            if self._subscribers[name] == 0:
                del self._subscribers[name]

    @rpc
    def unsubscribeToMicroEvent(self, name: str, callbackModule: str) -> None:
        self.unsubscribeToEvent(name, callbackModule)

    @rpc
    def getSubscribers(self, name: str) -> int:
        with self.store.lock:
            return self._subscribers.get(name, 0)

    @rpc
    def getTimestamp(self, key: str) -> list[Any]:
        """``[value, seconds, microseconds]`` of the last write, as NAOqi."""
        with self.store.lock:
            e = self.store.entry(key)
        frac, whole = math.modf(e.timestamp)
        return [e.value, int(whole), int(round(frac * 1e6))]

    @rpc
    def getEventHistory(self, name: str) -> list[list[Any]]:
        """The last ``history_size`` occurrences as ``[value, timestamp]``."""
        with self.store.lock:
            return self.store.history(name)

    @rpc
    def getEventList(self) -> list[str]:
        with self.store.lock:
            return self.store.events()

    @rpc
    def getMicroEventList(self) -> list[str]:
        return self.getEventList()

    @rpc
    def getType(self, key: str) -> str:
        with self.store.lock:
            return type_name(self.store.get(key))

    @rpc
    def setDescription(self, name: str, description: str) -> None:
        """Attach a description to a key or event (getDescriptionList returns it)."""
        with self.store.lock:
            self.store.entry(name)  # an unknown key is an error naming it
            if not isinstance(description, str):
                raise BadArgumentsError(f"ALMemory.setDescription: description must be a string, got {description!r}")
            self._descriptions[name] = description

    @rpc
    def getDescriptionList(self, keys: list[str]) -> list[list[Any]]:
        """Per key: [name, type, description] (the description "" when none was set)."""
        with self.store.lock:
            return [[k, type_name(self.store.get(k)), self._descriptions.get(k, "")] for k in keys]

