#ifndef CGNP_TOOLS_FASTDDS_MONITOR_TOPIC_WATCH_H_
#define CGNP_TOOLS_FASTDDS_MONITOR_TOPIC_WATCH_H_

// One of the project's state topics read by Fast DDS, printed as JSON lines on stdout:
//   a sample:          {"topic":..., every member..., "writer": "<16 hex>", "alive": true}
//   an instance gone:  {"topic":..., "<key>": ..., "writer": ..., "alive": false,
//                       "state": "disposed" | "no_writers"}
//   writers matched:   {"topic":..., "matched_writers": N}   (each time N changes)
// The reader asks for what the project's writers offer (idl/README.md): RELIABLE and
// TRANSIENT_LOCAL, so a monitor that joins late gets every instance's latest sample at
// once. Single-threaded: Poll() takes what arrived, no listener runs our code.
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <nlohmann/json.hpp>

#include "sample_json.h"

namespace cgnp_fastdds {

// One JSON object as one line on stdout, flushed (a test or a pipe reads it at once); bytes
// that are not UTF-8 are replaced rather than ending the program.
inline void PrintLine(const nlohmann::json& line) {
  std::printf("%s\n", line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  std::fflush(stdout);
}

template <typename Sample, typename PubSubType>
class TopicWatch {
 public:
  TopicWatch(eprosima::fastdds::dds::DomainParticipant* participant, eprosima::fastdds::dds::Subscriber* subscriber,
             const char* topic_name)
      : topic_name_(topic_name) {
    namespace fdds = eprosima::fastdds::dds;
    fdds::TypeSupport type(new PubSubType());
    // The type name is the IDL's scoped name ("cgnp::Progress"), the name Cyclone's idlc
    // registers: without type information, the two sides match on it.
    if (type.register_type(participant) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("cannot register the type of ") + topic_name);
    fdds::Topic* topic = participant->create_topic(topic_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!topic) throw std::runtime_error(std::string("cannot create topic ") + topic_name);
    fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = 16;   // as `monitor`'s reader: a burst between two polls is not lost
    qos.data_sharing().off();   // Fast DDS's shared-memory delivery: for Fast DDS writers only
    reader_ = subscriber->create_datareader(topic, qos);
    if (!reader_) throw std::runtime_error(std::string("cannot create a reader of ") + topic_name);
  }

  void Poll() {
    namespace fdds = eprosima::fastdds::dds;
    Sample sample;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        keys_[info.instance_handle] = KeyOf(sample);
        nlohmann::json line = SampleJson(sample);
        line["writer"] = WriterHex(info);
        line["alive"] = true;
        PrintLine(line);
      } else {
        // A dispose or an unregister carries no data: the key is the instance's, learnt from
        // its samples.
        const auto key = keys_.find(info.instance_handle);
        PrintLine({{"topic", topic_name_},
                   {KeyName(sample), key == keys_.end() ? std::string() : key->second},
                   {"writer", WriterHex(info)},
                   {"alive", false},
                   {"state", InstanceStateName(info.instance_state)}});
      }
    }
    fdds::SubscriptionMatchedStatus matched;
    if (reader_->get_subscription_matched_status(matched) == ReturnCode_t::RETCODE_OK &&
        matched.current_count != matched_) {
      matched_ = matched.current_count;
      PrintLine({{"topic", topic_name_}, {"matched_writers", matched_}});
    }
  }

 private:
  std::string topic_name_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::map<eprosima::fastdds::dds::InstanceHandle_t, std::string> keys_;
  std::int32_t matched_ = 0;
};

}  // namespace cgnp_fastdds

#endif  // CGNP_TOOLS_FASTDDS_MONITOR_TOPIC_WATCH_H_
