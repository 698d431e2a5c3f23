#pragma once
// the one way the learning layer runs independent pieces of work on several threads

#include <cstddef>
#include <functional>

namespace brio::learning {

// runs work(i, thread) for every i in [0, count) on up to jobs threads (thread: 0 to the threads used - 1, for state
// a thread keeps between its items), each i once, taken in order as threads come free; the first exception stops
// the items not yet taken and is rethrown once every thread has finished
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t i, int thread)>& work);

}  // namespace brio::learning
