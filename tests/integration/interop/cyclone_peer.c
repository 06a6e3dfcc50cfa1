/* curvetrack-cyclone-peer DOMAIN N: a Cyclone DDS participant (C, not Fast DDS) that uses
 * curvetrack's topics under the ROS 2 type names, as a node on rmw_cyclonedds would: it reads N
 * TrackingStatus samples from rt/uav1/control/tracking and prints them, then writes one
 * MissionRequest on rt/uav1/mission/request (a path the planner accepts). Exit 0 when both were
 * done, 1 otherwise (30 s for each). tests/integration/interop/test_cyclone.cpp runs it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "dds/dds.h"
#include "CycloneTypes.h"

static int fail(const char* what, dds_return_t rc)
{
  fprintf(stderr, "cyclone-peer: %s: %s\n", what, dds_strretcode(rc));
  return 1;
}

int main(int argc, char** argv)
{
  const dds_domainid_t domain = argc > 1 ? (dds_domainid_t)atoi(argv[1]) : 0;
  const int wanted = argc > 2 ? atoi(argv[2]) : 3;
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("participant", participant);
  const dds_entity_t tracking_topic =
      dds_create_topic(participant, &curvetrack_msgs_msg_dds__TrackingStatus__desc, "rt/uav1/control/tracking", NULL, NULL);
  const dds_entity_t request_topic =
      dds_create_topic(participant, &curvetrack_msgs_msg_dds__MissionRequest__desc, "rt/uav1/mission/request", NULL, NULL);
  if (tracking_topic < 0 || request_topic < 0) return fail("topic", tracking_topic < 0 ? tracking_topic : request_topic);

  dds_qos_t* rq = dds_create_qos();
  dds_qset_reliability(rq, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(rq, DDS_HISTORY_KEEP_LAST, 5);
  const dds_entity_t reader = dds_create_reader(participant, tracking_topic, rq, NULL);
  dds_delete_qos(rq);
  if (reader < 0) return fail("reader", reader);

  dds_qos_t* wq = dds_create_qos();
  dds_qset_reliability(wq, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(wq, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t writer = dds_create_writer(participant, request_topic, wq, NULL);
  dds_delete_qos(wq);
  if (writer < 0) return fail("writer", writer);

  int got = 0;
  for (int waited = 0; got < wanted && waited < 3000; ++waited) {  /* 30 s */
    void* samples[1] = {NULL};
    dds_sample_info_t infos[1];
    const dds_return_t n = dds_take(reader, samples, infos, 1, 1);
    if (n > 0 && infos[0].valid_data) {
      const curvetrack_msgs_msg_dds__TrackingStatus_* t = samples[0];
      printf("tracking path_id=%u s=%.3f x_e=%.3f y_e=%.3f frame_id=%s\n", t->path_id, t->s, t->x_e, t->y_e,
             t->header.frame_id);
      fflush(stdout);
      ++got;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    else dds_sleepfor(DDS_MSECS(10));
  }
  if (got < wanted) {
    fprintf(stderr, "cyclone-peer: %d of %d tracking samples\n", got, wanted);
    return 1;
  }

  dds_publication_matched_status_t matched;
  for (int waited = 0; waited < 3000; ++waited) {
    dds_get_publication_matched_status(writer, &matched);
    if (matched.current_count > 0) break;
    dds_sleepfor(DDS_MSECS(10));
  }
  if (matched.current_count == 0) {
    fprintf(stderr, "cyclone-peer: the planner's request reader did not match\n");
    return 1;
  }
  curvetrack_msgs_msg_dds__Point2_ points[4] = {{0.0, 0.0}, {800.0, 600.0}, {1600.0, 0.0}, {2400.0, 600.0}};
  curvetrack_msgs_msg_dds__MissionRequest_ request;
  memset(&request, 0, sizeof request);
  request.header.frame_id = "enu";
  request.frame = "enu";
  request.closed = false;
  request.v_d = 19.0;
  request.box.v_min = 15.0;
  request.box.v_max = 25.0;
  request.box.w_max = 0.5;
  request.waypoints._buffer = points;
  request.waypoints._length = 4;
  request.waypoints._maximum = 4;
  const dds_return_t rc = dds_write(writer, &request);
  if (rc != DDS_RETCODE_OK) return fail("write", rc);
  printf("request written\n");
  fflush(stdout);
  dds_sleepfor(DDS_SECS(2));  /* a reliable writer: let the request be acknowledged */
  dds_delete(participant);
  return 0;
}
