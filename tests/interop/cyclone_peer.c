/* cyclone_peer: a Cyclone DDS participant speaking the ROS 2 wire conventions (rt/ topics,
 * pkg::msg::dds_::Name_ types), as a ROS 2 Jazzy node on rmw_cyclonedds would.
 *   cyclone_peer sub-safety-distance TIMEOUT_S   late-joins rt/uav/safety_distance (reliable,
 *                                                transient-local) and prints the first sample
 *   cyclone_peer pub-point X Y COUNT              publishes PointStamped on rt/interop/point
 *   cyclone_peer pub-safety-distance R_S HOLD_S   publishes SafetyDistance on rt/uav/safety_distance
 *                                                with the latched QoS (as `ros2 topic pub --qos-durability
 *                                                transient_local` would) once matched, keeps it HOLD_S
 *   cyclone_peer sub-graph SECONDS               reads ros_discovery_info (rmw_dds_common's
 *                                                ParticipantEntitiesInfo, Jazzy layout) for SECONDS
 *                                                and prints one JSON line per participant: its GID's
 *                                                first bytes and each node with its reader/writer counts
 * Discovery: unicast on 127.0.0.1 only (CYCLONEDDS_URI set by the test), no multicast. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "ros2_dds_types.h"

/* The domain is ROS_DOMAIN_ID, as rmw_cyclonedds_cpp does it. */
static dds_domainid_t ros_domain(void) {
  const char* env = getenv("ROS_DOMAIN_ID");
  return env && *env ? (dds_domainid_t)atoi(env) : 0;
}

/* The contract's latched QoS (ROS 2 "transient local"): reliable, transient-local, keep-last 1. */
static dds_qos_t* latched_qos(void) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  return q;
}

static int sub_safety_distance(double timeout_s) {
  dds_entity_t p = dds_create_participant(ros_domain(), NULL, NULL);
  if (p < 0) {
    fprintf(stderr, "cyclone_peer: participant: %s\n", dds_strretcode(-p));
    return 2;
  }
  dds_entity_t t =
      dds_create_topic(p, &bilateral_msgs_msg_dds__SafetyDistance__desc, "rt/uav/safety_distance", NULL, NULL);
  dds_qos_t* q = latched_qos();
  dds_entity_t r = dds_create_reader(p, t, q, NULL);
  dds_delete_qos(q);
  if (r < 0) {
    fprintf(stderr, "cyclone_peer: reader: %s\n", dds_strretcode(-r));
    return 2;
  }
  void* samples[1];
  samples[0] = bilateral_msgs_msg_dds__SafetyDistance___alloc(); /* the macro ends in ';' */
  dds_sample_info_t info[1];
  const dds_time_t end = dds_time() + (dds_duration_t)(timeout_s * 1e9);
  int rc = 1;
  while (dds_time() < end) {
    const int n = dds_take(r, samples, info, 1, 1);
    if (n > 0 && info[0].valid_data) {
      const bilateral_msgs_msg_dds__SafetyDistance_* s = samples[0];
      printf(
          "{\"r_s\":%.17g,\"r_i\":%.17g,\"r_o\":%.17g,\"level\":%u,\"level_count\":%u,\"source\":%u,"
          "\"set_by\":\"%s\",\"frame_id\":\"%s\",\"sec\":%d}\n",
          s->r_s, s->r_i, s->r_o, s->level, s->level_count, s->source, s->set_by, s->header.frame_id,
          s->header.stamp.sec);
      fflush(stdout);
      rc = 0;
      break;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  bilateral_msgs_msg_dds__SafetyDistance__free(samples[0], DDS_FREE_ALL);
  dds_delete(p);
  if (rc) fprintf(stderr, "cyclone_peer: no sample within %.1f s\n", timeout_s);
  return rc;
}

static int pub_point(double x, double y, int count) {
  dds_entity_t p = dds_create_participant(ros_domain(), NULL, NULL);
  if (p < 0) {
    fprintf(stderr, "cyclone_peer: participant: %s\n", dds_strretcode(-p));
    return 2;
  }
  dds_entity_t t = dds_create_topic(p, &geometry_msgs_msg_dds__PointStamped__desc, "rt/interop/point", NULL, NULL);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_entity_t w = dds_create_writer(p, t, q, NULL);
  dds_delete_qos(q);
  if (w < 0) {
    fprintf(stderr, "cyclone_peer: writer: %s\n", dds_strretcode(-w));
    return 2;
  }
  /* Wait (bounded) for a matched reader, then publish. */
  for (int k = 0; k < 500; ++k) {
    dds_publication_matched_status_t st;
    dds_get_publication_matched_status(w, &st);
    if (st.current_count > 0) break;
    dds_sleepfor(DDS_MSECS(10));
  }
  geometry_msgs_msg_dds__PointStamped_ m;
  memset(&m, 0, sizeof m);
  m.header.frame_id = "map";
  m.header.stamp.sec = 42;
  m.point.x = x;
  m.point.y = y;
  m.point.z = 1.25;
  for (int k = 0; k < count; ++k) {
    dds_write(w, &m);
    dds_sleepfor(DDS_MSECS(100));
  }
  dds_sleepfor(DDS_MSECS(500));
  dds_delete(p);
  return 0;
}

static int pub_safety_distance(double r_s, double hold_s) {
  dds_entity_t p = dds_create_participant(ros_domain(), NULL, NULL);
  if (p < 0) {
    fprintf(stderr, "cyclone_peer: participant: %s\n", dds_strretcode(-p));
    return 2;
  }
  dds_entity_t t =
      dds_create_topic(p, &bilateral_msgs_msg_dds__SafetyDistance__desc, "rt/uav/safety_distance", NULL, NULL);
  dds_qos_t* q = latched_qos();
  dds_entity_t w = dds_create_writer(p, t, q, NULL);
  dds_delete_qos(q);
  if (w < 0) {
    fprintf(stderr, "cyclone_peer: writer: %s\n", dds_strretcode(-w));
    return 2;
  }
  /* Wait (bounded) for the first matched reader, so the sample is not only in the history. */
  dds_publication_matched_status_t st;
  const dds_time_t match_end = dds_time() + DDS_SECS(10);
  do {
    dds_get_publication_matched_status(w, &st);
    if (st.current_count > 0) break;
    dds_sleepfor(DDS_MSECS(10));
  } while (dds_time() < match_end);
  bilateral_msgs_msg_dds__SafetyDistance_ s;
  memset(&s, 0, sizeof s);
  s.header.frame_id = "map";
  s.r_s = r_s;
  s.r_i = 0.31;
  s.r_o = 0.62;
  s.level_count = 12;
  s.source = 3;
  s.set_by = "cyclone_peer";
  const dds_return_t rc = dds_write(w, &s);
  if (rc < 0) {
    fprintf(stderr, "cyclone_peer: write: %s\n", dds_strretcode(-rc));
    return 2;
  }
  printf("{\"published_r_s\":%.17g,\"matched\":%d}\n", r_s, (int)st.current_count);
  fflush(stdout);
  dds_sleepfor((dds_duration_t)(hold_s * 1e9));
  dds_delete(p);
  return 0;
}

/* As rmw_dds_common's graph cache reads it: reliable, transient-local, keep-all. */
static int sub_graph(double seconds) {
  dds_entity_t p = dds_create_participant(ros_domain(), NULL, NULL);
  if (p < 0) {
    fprintf(stderr, "cyclone_peer: participant: %s\n", dds_strretcode(-p));
    return 2;
  }
  dds_entity_t t =
      dds_create_topic(p, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc, "ros_discovery_info", NULL, NULL);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_entity_t r = dds_create_reader(p, t, q, NULL);
  dds_delete_qos(q);
  if (r < 0) {
    fprintf(stderr, "cyclone_peer: reader: %s\n", dds_strretcode(-r));
    return 2;
  }
  void* samples[1];
  samples[0] = rmw_dds_common_msg_dds__ParticipantEntitiesInfo___alloc();
  dds_sample_info_t info[1];
  const dds_time_t end = dds_time() + (dds_duration_t)(seconds * 1e9);
  int seen = 0;
  while (dds_time() < end) {
    while (dds_take(r, samples, info, 1, 1) > 0) {
      if (!info[0].valid_data) continue;
      const rmw_dds_common_msg_dds__ParticipantEntitiesInfo_* s = samples[0];
      printf("{\"gid\":\"");
      for (int k = 0; k < 16; ++k) printf("%02x", s->gid.data[k]);
      printf("\",\"nodes\":[");
      for (uint32_t n = 0; n < s->node_entities_info_seq._length; ++n) {
        const rmw_dds_common_msg_dds__NodeEntitiesInfo_* e = &s->node_entities_info_seq._buffer[n];
        printf("%s{\"namespace\":\"%s\",\"name\":\"%s\",\"readers\":%u,\"writers\":%u}", n ? "," : "",
               e->node_namespace, e->node_name, e->reader_gid_seq._length, e->writer_gid_seq._length);
      }
      printf("]}\n");
      fflush(stdout);
      ++seen;
    }
    dds_sleepfor(DDS_MSECS(20));
  }
  rmw_dds_common_msg_dds__ParticipantEntitiesInfo__free(samples[0], DDS_FREE_ALL);
  dds_delete(p);
  return seen > 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc == 3 && strcmp(argv[1], "sub-graph") == 0) return sub_graph(atof(argv[2]));
  if (argc == 4 && strcmp(argv[1], "pub-safety-distance") == 0)
    return pub_safety_distance(atof(argv[2]), atof(argv[3]));
  if (argc == 3 && strcmp(argv[1], "sub-safety-distance") == 0) return sub_safety_distance(atof(argv[2]));
  if (argc == 5 && strcmp(argv[1], "pub-point") == 0) return pub_point(atof(argv[2]), atof(argv[3]), atoi(argv[4]));
  fprintf(stderr,
          "usage: cyclone_peer sub-safety-distance TIMEOUT_S | pub-point X Y COUNT | pub-safety-distance R_S HOLD_S\n");
  return 2;
}
