#pragma once
/// \file huge_pages.h
/// Large buffers on transparent huge pages. A kit of a million faces touches some hundreds of
/// megabytes once each (the file, the soup of points, the adjacency, the flood's buffers, the
/// pictures), and with 4 KiB pages a third of reading such a mesh is the kernel faulting
/// pages in (docs/benchmarks.md). Where the kernel gives huge pages only to memory that asks
/// for them (transparent_hugepage "madvise"), glibc's allocator asks when the tunable
/// glibc.malloc.hugetlb=1 is set, and it reads its tunables once, when the process starts.

#include <string>

namespace qc {

/// The GLIBC_TUNABLES value that also sets glibc.malloc.hugetlb=1, given the current value
/// (nullptr when unset) and the text of /sys/kernel/mm/transparent_hugepage/enabled (the mode
/// in brackets). Empty when nothing is to be done: the mode is not "madvise" ("always" gives
/// huge pages anyway, "never" none), or the current value already names glibc.malloc.hugetlb
/// (set by the user, to any value, or by an earlier run).
std::string tunables_for_huge_pages(const char* current, const std::string& thp_enabled);

/// Runs this program again (execv of /proc/self/exe, the same arguments) with GLIBC_TUNABLES
/// from tunables_for_huge_pages, before anything else is done; returns when nothing is to be
/// done or the run again fails (the program then goes on as it is). Only where glibc's
/// allocator is in use (not under AddressSanitizer) and on Linux. Call first thing in main.
/// \param argv main's argv (argv[argc] is null)
void rerun_with_huge_pages(char** argv);

}  // namespace qc
