// The service's DataReader listeners. They only take samples, note who wrote them and when,
// and hand them on (the registration thread, the command check); nothing slow runs in a DDS
// callback. Rejected and lost samples are logged: the first sign of instance limits that are
// too small or of an agent flooding a queue.
#pragma once

#include <fastdds/rtps/common/InstanceHandle.h>

#include <atomic>
#include <chrono>
#include <fastdds/dds/core/status/SampleRejectedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <limits>
#include <string>

#include "skylink/dds/take_all.hpp"
#include "skylink/dds/writer_identity.hpp"
#include "skylink/netsvc/loggers.hpp"

namespace skylink::netsvc {

template <class T>
class SampleListener final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Clock = std::chrono::steady_clock;
  // The sample, its writer, when it was taken (steady clock) and when it was written (the
  // writer's source timestamp, system clock, in seconds).
  using Handler = std::function<void(const T&, const dds::WriterGuid&, Clock::time_point, double)>;
  // A writer matched (true) or unmatched (false); on a DDS thread.
  using MatchHandler = std::function<void(const dds::WriterGuid&, bool)>;

  SampleListener(std::string topic, Handler handler, MatchHandler on_matched = {})
      : topic_(std::move(topic)),
        handler_(std::move(handler)),
        on_matched_(std::move(on_matched)) {}

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    dds::take_all<T>(*reader,
                     [this](const T& sample, const eprosima::fastdds::dds::SampleInfo& info) {
                       // Disposals and unregistrations of the agents' instances carry no data:
                       // nothing to do.
                       if (info.valid_data) {
                         handler_(sample, dds::writer_guid(info), Clock::now(),
                                  static_cast<double>(info.source_timestamp.seconds()) +
                                      static_cast<double>(info.source_timestamp.nanosec()) * 1e-9);
                       }
                     });
  }

  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    logger(kDdsLog)->debug("topic={}: writers matched={} (change {})", topic_, status.current_count,
                           status.current_count_change);
    if (on_matched_ && status.current_count_change != 0) {
      on_matched_(eprosima::fastrtps::rtps::iHandle2GUID(status.last_publication_handle),
                  status.current_count_change > 0);
    }
  }

  // Totals are cumulative, so one line a second says everything.
  void on_sample_rejected(eprosima::fastdds::dds::DataReader*,
                          const eprosima::fastdds::dds::SampleRejectedStatus& status) override {
    if (!warning_due(last_rejected_)) return;
    logger(kDdsLog)->warn(
        "topic={}: samples rejected total={} last_reason={} (1 instances, "
        "2 samples, 3 samples per instance limit)",
        topic_, status.total_count, static_cast<int>(status.last_reason));
  }

  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override {
    if (!warning_due(last_lost_)) return;
    logger(kDdsLog)->warn("topic={}: samples lost total={}", topic_, status.total_count);
  }

 private:
  static bool warning_due(std::atomic<Clock::rep>& last) {
    const Clock::rep now = Clock::now().time_since_epoch().count();
    const Clock::rep period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::seconds(1)).count();
    Clock::rep previous = last.load(std::memory_order_relaxed);
    return now - previous >= period &&
           last.compare_exchange_strong(previous, now, std::memory_order_relaxed);
  }

  std::string topic_;
  Handler handler_;
  MatchHandler on_matched_;
  std::atomic<Clock::rep> last_rejected_{std::numeric_limits<Clock::rep>::min() / 2};
  std::atomic<Clock::rep> last_lost_{std::numeric_limits<Clock::rep>::min() / 2};
};

}  // namespace skylink::netsvc
