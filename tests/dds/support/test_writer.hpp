// A DataWriter for tests, in the spirit of Fast DDS's blackbox PubSubWriter:
//   TestWriter<msg::LinkKpi> writer(participant);
//   writer.qos(edit).init();
//   ASSERT_TRUE(writer.wait_discovery(1));
//   writer.send(sample);
#pragma once

#include <chrono>
#include <cstddef>
#include <fastdds/dds/common/InstanceHandle.hpp>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "skylink/dds/participant.hpp"
#include "skylink/dds/topic_traits.hpp"
#include "support/wait_state.hpp"

namespace skylink::dds::testing {

template <class T, class PubSubT = typename TopicTraits<T>::PubSubType>
class TestWriter {
 public:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

  explicit TestWriter(Participant& participant) : participant_(participant) {}
  ~TestWriter() {
    if (writer_ != nullptr) {
      try {
        participant_.delete_writer(*writer_);
      } catch (...) {  // the participant's destructor deletes it anyway
      }
    }
  }
  TestWriter(const TestWriter&) = delete;
  TestWriter& operator=(const TestWriter&) = delete;

  // Edits the profile QoS before init().
  TestWriter& qos(WriterQosEdit edit) {
    edit_ = std::move(edit);
    return *this;
  }

  TestWriter& init() {
    const TopicId id = TopicTraits<T>::topic;
    PubSubT type;
    if (participant_.topic(id).get_type_name() != type.getName()) {
      throw std::logic_error(std::string("TestWriter: topic type is ") +
                             participant_.topic(id).get_type_name() + ", not " + type.getName());
    }
    WriterOptions options;
    options.listener = &listener_;
    options.edit_qos = edit_;
    writer_ = &participant_.create_writer(id, options);
    return *this;
  }

  // Waits until at least `readers` readers are matched; false on timeout.
  bool wait_discovery(std::size_t readers = 1,
                      std::chrono::milliseconds timeout = kDiscoveryTimeout) {
    return state_.wait_for(timeout, [&] { return listener_.matched >= readers; });
  }

  // Writes one sample; the DataWriter's return code. (In Fast DDS 2.9 write(void*) returns
  // bool, and ReturnCode_t converts implicitly from it, true becoming RETCODE_ERROR: use the
  // overload with an instance handle, which returns a real ReturnCode_t.)
  ReturnCode send(const T& sample) {
    T copy = sample;  // DataWriter::write takes a non-const pointer
    return writer_->write(&copy, eprosima::fastdds::dds::HANDLE_NIL);
  }

  eprosima::fastdds::dds::DataWriter& writer() { return *writer_; }

 private:
  struct Listener : eprosima::fastdds::dds::DataWriterListener {
    explicit Listener(WaitState& s) : state(s) {}
    void on_publication_matched(
        eprosima::fastdds::dds::DataWriter*,
        const eprosima::fastdds::dds::PublicationMatchedStatus& status) override {
      state.update([&] { matched = static_cast<std::size_t>(status.current_count); });
    }
    WaitState& state;
    std::size_t matched = 0;  // guarded by state
  };

  Participant& participant_;
  WriterQosEdit edit_;
  WaitState state_;
  Listener listener_{state_};
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;  // owned by participant_
};

}  // namespace skylink::dds::testing
