#pragma once
// How many CPUs this process may run on: its affinity mask, which a batch system (a Slurm
// allocation, taskset) narrows, rather than the machine's count.

namespace hstdyn::sweep {

int usable_cpus();

}  // namespace hstdyn::sweep
