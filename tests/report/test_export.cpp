// CSV export: the flattener of every recorded type, lockstep columns and byte identity.
#include "synthetic.hpp"
#include "common/topics.hpp"
#include "tools/report/csv_export.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace swiftlet::report {
namespace {

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

const CsvTable& table(const std::vector<CsvTable>& tables, const std::string& file) {
  for (const auto& t : tables) {
    if (t.file == file) return t;
  }
  throw std::runtime_error("no table " + file);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// One recording with one sample of every type, values chosen so each column is recognisable.
std::string write_every_type(const std::string& dir, const std::string& mode) {
  const std::string path = dir + "/recording.sqlite";
  test::Writer w(path);
  w.rec().set_meta("mode", mode);
  msg::GroundTruth g;
  g.stamp_ns(10);
  g.seq(1);
  g.p_WB({0.1, -2, 3e-20});
  g.v_WB_W({1, 2, 3});
  g.a_WB_W({4, 5, 6});
  g.q_WB({1, 0, 0, 0});
  g.w_WB_B({7, 8, 9});
  g.rotor_speed_radps({1, 2, 3, 4});
  g.on_ground(true);
  g.touchdown_speed_mps(NAN);
  w.add(topics::kTruth, g, 10, 11);
  msg::ImuSample imu;
  imu.stamp_ns(10);
  imu.w_WB_B({0.5, 0, 0});
  imu.f_B({0, 0, -9.81});
  w.add(topics::kImu, imu, 10, 11);
  msg::MocapPose mp;
  mp.stamp_ns(20);
  mp.origin_ns(20);
  mp.rigid_body_id(3);
  mp.p_WB({NAN, NAN, NAN});
  mp.q_WB({NAN, NAN, NAN, NAN});
  w.add(topics::kMocapPose, mp, 20, 21);
  msg::StateEstimate e;
  e.stamp_ns(30);
  e.position_trusted(true);
  e.mocap_age_s(INFINITY);
  w.add(topics::kState, e, 30, 31);
  msg::AttitudeSetpoint sp;
  sp.vehicle_id(2);
  sp.q_WB({1, 0, 0, 0});
  sp.w_WB_B_ff({-INFINITY, 0, 0});
  sp.source("bangbang");
  w.add(topics::kAttitudeSetpoint, sp, 40, 41);
  msg::GuidanceStatus s;
  s.controller("bangbang-comp");
  s.mode(msg::GUIDANCE_BRAKE);
  s.saturated_axis('x');
  s.solve_time_ns(777);
  s.reason("target, behind");
  w.add(topics::kGuidanceStatus, s, 50, 51);
  msg::MotorCommand mc;
  mc.rotor_speed_radps({0.1, 0.2, 0.3, 1.0 / 3.0});
  mc.failsafe(true);
  w.add(topics::kMotorCommand, mc, 60, 61);
  msg::Flightplan fp;
  fp.plan_id(5);
  fp.laps(3);
  msg::Waypoint wp;
  wp.p_W({1, 2, -1});
  wp.speed_mps(2);
  wp.controller("pid");
  fp.waypoints({wp, wp});
  w.add(topics::kFlightplan, fp, 70, 71);
  msg::Health h;
  h.stamp_ns(80);
  h.seq(4);
  h.name("mocap");
  h.state(msg::HEALTH_DEGRADED);
  h.detail("say \"hi\"");
  msg::DropCount d;
  d.topic("mocap/pose");
  d.reason("nan");
  d.count(12);
  h.drops({d});
  w.add(topics::health("mocap"), h, 80, 81);
  return path;
}

TEST(Export, HeadersAndRowsOfEveryType) {
  const std::string dir = test::fresh_dir("export_types");
  recorder::Recording rec(write_every_type(dir, "lockstep"), recorder::Recording::Mode::ReadOnly);
  ExportResult r;
  const auto t = export_tables(rec, true, &r);
  EXPECT_TRUE(r.skipped_topics.empty());
  EXPECT_EQ(r.undecodable, 0u);

  const auto& truth = table(t, "sim_truth.csv");
  EXPECT_EQ(joined(truth.header),
            "recv_ns,stamp_ns,seq,p_WB_0,p_WB_1,p_WB_2,v_WB_W_0,v_WB_W_1,v_WB_W_2,a_WB_W_0,a_WB_W_1,a_WB_W_2,q_WB_0,q_WB_1,"
            "q_WB_2,q_WB_3,w_WB_B_0,w_WB_B_1,w_WB_B_2,rotor_speed_radps_0,rotor_speed_radps_1,rotor_speed_radps_2,"
            "rotor_speed_radps_3,on_ground,touchdown_speed_mps");
  ASSERT_EQ(truth.rows.size(), 1u);
  EXPECT_EQ(joined(truth.rows[0]),
            "11,10,1,0.10000000000000001,-2,3.0000000000000003e-20,1,2,3,4,5,6,1,0,0,0,7,8,9,1,2,3,4,1,nan");

  EXPECT_EQ(joined(table(t, "sensors_imu.csv").header), "recv_ns,stamp_ns,seq,w_WB_B_0,w_WB_B_1,w_WB_B_2,f_B_0,f_B_1,f_B_2");
  EXPECT_EQ(joined(table(t, "sensors_imu.csv").rows[0]), "11,10,0,0.5,0,0,0,0,-9.8100000000000005");
  EXPECT_EQ(joined(table(t, "mocap_pose.csv").header),
            "recv_ns,stamp_ns,seq,origin_ns,rigid_body_id,p_WB_0,p_WB_1,p_WB_2,q_WB_0,q_WB_1,q_WB_2,q_WB_3,tracked,sent_ns");
  EXPECT_EQ(joined(table(t, "mocap_pose.csv").rows[0]), "21,20,0,20,3,nan,nan,nan,nan,nan,nan,nan,0,0");
  EXPECT_EQ(joined(table(t, "estimator_state.csv").header),
            "recv_ns,stamp_ns,seq,origin_ns,p_WB_0,p_WB_1,p_WB_2,v_WB_W_0,v_WB_W_1,v_WB_W_2,a_WB_W_0,a_WB_W_1,a_WB_W_2,"
            "q_WB_0,q_WB_1,q_WB_2,q_WB_3,w_WB_B_0,w_WB_B_1,w_WB_B_2,position_trusted,mocap_age_s,writer,strength");
  const auto& state_row = table(t, "estimator_state.csv").rows[0];
  EXPECT_EQ(state_row[state_row.size() - 3], "inf");
  EXPECT_EQ(joined(table(t, "guidance_attitude_setpoint.csv").header),
            "recv_ns,vehicle_id,stamp_ns,seq,origin_ns,q_WB_0,q_WB_1,q_WB_2,q_WB_3,thrust_n,w_WB_B_ff_0,w_WB_B_ff_1,"
            "w_WB_B_ff_2,source,writer,strength");
  EXPECT_EQ(joined(table(t, "guidance_attitude_setpoint.csv").rows[0]), "41,2,0,0,0,1,0,0,0,0,-inf,0,0,bangbang,,0");
  EXPECT_EQ(joined(table(t, "guidance_status.csv").header),
            "recv_ns,stamp_ns,seq,origin_ns,controller,writer,estimate_writer,mode,plan_id,waypoint_index,lap,flightplan_done,saturated_axis,"
            "switch_time_s,arrival_time_s,saturation_angle_rad,lateral_angle_rad,evaluations,reason,plans_refused,"
            "refused_plan_id,refusal");
  EXPECT_EQ(joined(table(t, "guidance_status.csv").rows[0]),
            "51,0,0,0,bangbang-comp,,,GUIDANCE_BRAKE,0,0,0,0,x,0,0,0,0,0,target, behind,0,0,");
  EXPECT_EQ(joined(table(t, "attitude_motor_command.csv").header),
            "recv_ns,stamp_ns,seq,origin_ns,rotor_speed_radps_0,rotor_speed_radps_1,rotor_speed_radps_2,"
            "rotor_speed_radps_3,failsafe,setpoint_writer");
  EXPECT_EQ(table(t, "attitude_motor_command.csv").rows[0][7], "0.33333333333333331");
  EXPECT_EQ(joined(table(t, "mission_flightplan.csv").header),
            "recv_ns,stamp_ns,seq,plan_id,laps,loop_start,waypoints_count");
  EXPECT_EQ(joined(table(t, "mission_flightplan.csv").rows[0]), "71,0,0,5,3,0,2");
  const auto& wps = table(t, "mission_flightplan_waypoints.csv");
  EXPECT_EQ(joined(wps.header),
            "parent_seq,parent_stamp_ns,index,p_W_0,p_W_1,p_W_2,speed_mps,acceptance_radius_m,heading_rad,controller");
  ASSERT_EQ(wps.rows.size(), 2u);
  EXPECT_EQ(joined(wps.rows[1]), "0,0,1,1,2,-1,2,0,0,pid");
  EXPECT_EQ(joined(table(t, "mocap_health.csv").header), "recv_ns,stamp_ns,seq,name,state,detail,loops_count,drops_count,peers_count");
  EXPECT_EQ(joined(table(t, "mocap_health.csv").rows[0]), "81,80,4,mocap,HEALTH_DEGRADED,say \"hi\",0,1,0");
  EXPECT_EQ(joined(table(t, "mocap_health_loops.csv").header),
            "parent_seq,parent_stamp_ns,index,name,target_hz,achieved_hz,period_error_p99_us");
  EXPECT_TRUE(table(t, "mocap_health_loops.csv").rows.empty());
  EXPECT_EQ(joined(table(t, "mocap_health_drops.csv").header), "parent_seq,parent_stamp_ns,index,topic,reason,count");
  EXPECT_EQ(joined(table(t, "mocap_health_drops.csv").rows[0]), "4,80,0,mocap/pose,nan,12");

  // CSV quoting of the text cells.
  const std::string csv = to_csv(table(t, "guidance_status.csv"));
  EXPECT_NE(csv.find(",\"target, behind\",0,0,\n"), std::string::npos);
  EXPECT_NE(to_csv(table(t, "mocap_health.csv")).find(",\"say \"\"hi\"\"\","), std::string::npos);
}

TEST(Export, RealTimeDropsRecvAndKeepsSolveTime) {
  const std::string dir = test::fresh_dir("export_realtime");
  recorder::Recording rec(write_every_type(dir, "realtime"), recorder::Recording::Mode::ReadOnly);
  const std::string out = dir + "/csv";
  export_csv(rec, out);
  const std::string status = read(out + "/guidance_status.csv");
  EXPECT_EQ(status.rfind("stamp_ns,seq,origin_ns,controller,", 0), 0u) << status;
  EXPECT_NE(status.find(",solve_time_ns,reason,plans_refused,refused_plan_id,refusal\n"), std::string::npos);
  EXPECT_NE(status.find(",777,"), std::string::npos);
  EXPECT_EQ(read(out + "/sim_truth.csv").find("recv_ns"), std::string::npos);
}

TEST(Export, SameInputGivesIdenticalBytes) {
  const std::string a = test::fresh_dir("export_same_a"), b = test::fresh_dir("export_same_b");
  test::write_forward(a + "/recording.sqlite");
  test::write_forward(b + "/recording.sqlite");
  std::vector<std::string> files;
  for (const auto& d : {a, b}) {
    recorder::Recording rec(d + "/recording.sqlite", recorder::Recording::Mode::ReadOnly);
    files = export_csv(rec, d + "/csv").files;
  }
  ASSERT_GE(files.size(), 9u);
  for (const auto& f : files) {
    const std::string x = read(a + "/csv/" + f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, read(b + "/csv/" + f)) << f;
  }
  // Lockstep: the wall-clock solve time is not exported.
  EXPECT_EQ(read(a + "/csv/guidance_status.csv").find("solve_time_ns"), std::string::npos);
  EXPECT_EQ(read(a + "/csv/guidance_status.csv").find("12345"), std::string::npos);
}

TEST(Export, UnwritableFolderIsAClearError) {
  const std::string dir = test::fresh_dir("export_unwritable");
  test::write_circuit(dir + "/recording.sqlite");
  std::ofstream(dir + "/file") << "x";
  recorder::Recording rec(dir + "/recording.sqlite", recorder::Recording::Mode::ReadOnly);
  try {
    export_csv(rec, dir + "/file/sub");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/file/sub"), std::string::npos) << e.what();
  }
}

TEST(Export, FormatDouble) {
  EXPECT_EQ(format_double(0.1), "0.10000000000000001");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(1e300), "1.0000000000000001e+300");
  EXPECT_EQ(format_double(-NAN), "nan");
  EXPECT_EQ(topic_file_stem("guidance/attitude_setpoint"), "guidance_attitude_setpoint");
}

}  // namespace
}  // namespace swiftlet::report
