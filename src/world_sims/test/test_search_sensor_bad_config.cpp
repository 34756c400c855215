// Config validation: search_sensor_node given a bad ~env rejects it for that reason: it
// logs an error naming the environment, exits with status 1 and never advertises its
// outputs. The same node started the same way with a good ~env runs and advertises them,
// so the rejection is the environment's doing, not a node that cannot start at all.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

namespace {
struct Child {
  pid_t pid = -1;
  int out_fd = -1;
  std::string output;
  int status = -1;  ///< exit status, or -1 while running / if killed by a signal
};

/// Starts search_sensor_node as `name` with private ~env = env (argv-style, no shell).
Child start(const std::string& name, const std::string& env) {
  Child c;
  int fds[2];
  if (pipe(fds) != 0) return c;
  c.pid = fork();
  if (c.pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<std::string> args = {SEARCH_SENSOR_NODE_EXE, "__name:=" + name, "_env:=" + env};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[1]);
  c.out_fd = fds[0];
  fcntl(c.out_fd, F_SETFL, O_NONBLOCK);
  return c;
}

void drain(Child& c) {
  char buf[4096];
  ssize_t n;
  while ((n = read(c.out_fd, buf, sizeof buf)) > 0) c.output.append(buf, static_cast<std::size_t>(n));
}

/// Waits (wall clock, up to `limit_s`) for the child to exit; true if it did.
bool waitExit(Child& c, double limit_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(limit_s);
  while (ros::WallTime::now() < end) {
    drain(c);
    int st = 0;
    if (waitpid(c.pid, &st, WNOHANG) == c.pid) {
      drain(c);
      c.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      return true;
    }
    ros::WallDuration(0.05).sleep();
  }
  return false;
}

bool advertised(const std::string& topic) {
  ros::master::V_TopicInfo topics;
  if (!ros::master::getTopics(topics)) return false;
  for (const auto& t : topics)
    if (t.name == topic) return true;
  return false;
}
}  // namespace

TEST(SearchSensorBadConfig, LaunchedNodeWithBadEnvironmentNeverAdvertises) {
  // search_sensor_bad (launch file, ~env no_such_environment): poll while it starts and fails
  bool seen = false;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(6.0);
  while (ros::WallTime::now() < end) {
    seen = seen || advertised("/search/detections") || advertised("/search/truth");
    ros::WallDuration(0.2).sleep();
  }
  EXPECT_FALSE(seen);
  std::vector<std::string> nodes;
  ASSERT_TRUE(ros::master::getNodes(nodes));
  for (const auto& n : nodes) EXPECT_NE(n, "/search_sensor_bad") << "the node with a bad ~env is still registered";
}

TEST(SearchSensorBadConfig, BadEnvironmentIsNamedAndExitsWithStatus1) {
  Child c = start("search_sensor_bad_env", "no_such_environment");
  ASSERT_GT(c.pid, 0);
  const bool exited = waitExit(c, 20.0);
  if (!exited) kill(c.pid, SIGKILL), waitpid(c.pid, nullptr, 0);
  ASSERT_TRUE(exited) << "the node kept running with a bad ~env; output:\n" << c.output;
  EXPECT_EQ(c.status, 1) << c.output;
  EXPECT_NE(c.output.find("search_sensor_node: "), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("no_such_environment"), std::string::npos) << "the error does not name the environment:\n"
                                                                     << c.output;
}

TEST(SearchSensorBadConfig, SameStartWithGoodEnvironmentRuns) {
  Child c = start("search_sensor_good_env", "snr3");
  ASSERT_GT(c.pid, 0);
  bool up = false;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20.0);
  while (!up && ros::WallTime::now() < end) {
    drain(c);
    up = advertised("/search/detections");
    int st = 0;
    if (!up && waitpid(c.pid, &st, WNOHANG) == c.pid) break;
    ros::WallDuration(0.1).sleep();
  }
  EXPECT_TRUE(up) << "the control node (~env snr3) did not come up; output:\n" << c.output;
  kill(c.pid, SIGINT);
  if (!waitExit(c, 10.0)) kill(c.pid, SIGKILL), waitpid(c.pid, nullptr, 0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_search_sensor_bad_config");
  return RUN_ALL_TESTS();
}
