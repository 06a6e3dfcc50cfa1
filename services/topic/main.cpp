// curvetrack-topic list | echo TOPIC | hz TOPIC | info TOPIC — like `ros2 topic`, from any
// process on the same DDS domain (ROS_DOMAIN_ID) and profile (--dds-profile); contract prints
// the topic contract (dds/topics.hpp) without joining a domain.
#include <iostream>

#include "config/command_line.hpp"
#include "core/input_error.hpp"
#include "dds/shutdown.hpp"
#include "dds/topics.hpp"
#include "service/log.hpp"
#include "service/node_options.hpp"
#include "service/run_service.hpp"
#include "topic/topic_command.hpp"
#include "topic/topic_node.hpp"
#include "topic/topic_views.hpp"

int main(int argc, char** argv)
{
  using namespace curvetrack;
  dds::Shutdown::install();
  topic::TopicFlags flags;
  const config::Parameters args = config::parse_or_exit(argc, argv, topic::topic_schema(), flags.command_line());
  topic::TopicCommand command;
  try {
    command = flags.command(args.ns);
    if (!command.type_name.empty()) topic::EchoPrinter(command.type_name, topic::EchoPrinter::Format::kYaml);
  } catch (const InputError& e) {
    config::exit_with_input_error(argv[0], e);
  } catch (const std::invalid_argument& e) {
    config::exit_with_input_error(argv[0], InputError("<command line>", "--type", 0, e.what()));
  }
  config::exit_if_checked(args);  // --check: the command line passed
  if (command.verb == topic::TopicCommand::Verb::kContract) {
    std::cout << dds::topics::markdown_table() << std::flush;
    return service::kExitSuccess;
  }
  return service::run_service(argv[0], [&] {
    dds::Node node(service::node_options(args));
    return topic::run_topic(node, command, std::cout, std::cerr);
  });
}
