// Debian 12's Fast DDS 2.9 is built without NDEBUG, so its reader-side WriterProxy asserts
// on every received DATA and HEARTBEAT that the calling thread owns the reader's mutex, and
// each assert asks the kernel for the thread id: syscall(SYS_gettid). perf put those system
// calls at ~38 % of skylink-netsvc's CPU at 10,000 UAVs on this (paravirtualised) machine.
//
// thread_id_cache.cpp defines `syscall` in every program that links skylink_dds_common and
// answers SYS_gettid from a per-thread cache; every other call goes to the C library
// unchanged. The id it returns is the kernel's own, so the asserts keep their meaning. A
// forked child drops the cache. SKYLINK_NO_TID_CACHE=1 in the environment turns it off (to
// measure the difference).
#pragma once

namespace skylink::dds {

// Whether SYS_gettid is answered from the cache in this process. Participant calls it, which
// also makes sure the linker keeps the interposing definition in every DDS program.
bool thread_id_cache_enabled();

}  // namespace skylink::dds
