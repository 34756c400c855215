#pragma once
/**
 * @file master_watch.h
 * What a node does when the ROS master goes away and comes back. ROS 1's roscpp registers a
 * node's topics and services once, at start: a restarted master knows none of them, so no new
 * subscriber finds the node's publishers and no new publisher reaches its subscribers, while
 * the existing connections go on working. Nothing is logged.
 *
 * watchMaster() starts a thread that asks the master for its pid every period_s of wall time:
 *  - master unreachable: one error on standard error naming the master URI (existing
 *    connections go on; new ones cannot be made). Not through rosconsole: see the code;
 *  - master back with the same pid: one ROS_WARN;
 *  - a different master (restarted): the node registers again every topic it publishes and
 *    subscribes to and every service it offers (the lists come from the node's own XML-RPC
 *    slave API, services from the last list the old master gave at a check: a service
 *    advertised less than one period before the master died is not restored), connects its subscribers to
 *    the publishers the new master names, and reports the counts on standard error at once
 *    and as a ROS_WARN one period later. The parameter
 *    server is not restored (parameters lived in the old master); nodes read theirs at start.
 */
#include <chrono>
#include <cstdio>
#include <set>
#include <string>
#include <thread>

#include <ros/connection_manager.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <ros/this_node.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpc.h>

namespace vehicle_sims {
namespace master_watch_detail {

/** The master's pid, or -1 when it cannot be reached. */
inline int masterPid() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getPid", args, result, payload, false)) return -1;
  return payload.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(payload) : -1;
}

/** Calls a method of this node's own slave API; returns its payload (or an invalid value). */
inline XmlRpc::XmlRpcValue callSelf(const std::string& method, XmlRpc::XmlRpcValue& args) {
  std::string host;
  std::uint32_t port = 0;
  XmlRpc::XmlRpcValue result;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port)) return result;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  if (!client.execute(method.c_str(), args, result) || result.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      result.size() != 3)
    return XmlRpc::XmlRpcValue();
  return result[2];
}

/** Names of the services the master lists for this node. */
inline std::set<std::string> myServices() {
  std::set<std::string> out;
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false) ||
      payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() != 3)
    return out;
  XmlRpc::XmlRpcValue& services = payload[2];
  for (int i = 0; i < services.size(); ++i) {
    XmlRpc::XmlRpcValue& providers = services[i][1];
    for (int j = 0; j < providers.size(); ++j)
      if (static_cast<std::string>(providers[j]) == ros::this_node::getName())
        out.insert(static_cast<std::string>(services[i][0]));
  }
  return out;
}

/** Registers this node's topics and the given services with the (new) master; returns counts. */
inline void registerAgain(const std::set<std::string>& services, int* pubs, int* subs, int* srvs) {
  const std::string& me = ros::this_node::getName();
  const std::string api = ros::XMLRPCManager::instance()->getServerURI();
  *pubs = *subs = *srvs = 0;
  XmlRpc::XmlRpcValue self_args;
  self_args[0] = me;
  XmlRpc::XmlRpcValue published = callSelf("getPublications", self_args);
  for (int i = 0; published.getType() == XmlRpc::XmlRpcValue::TypeArray && i < published.size(); ++i) {
    XmlRpc::XmlRpcValue a, r, p;
    a[0] = me;
    a[1] = published[i][0];
    a[2] = published[i][1];
    a[3] = api;
    if (ros::master::execute("registerPublisher", a, r, p, false)) ++*pubs;
  }
  XmlRpc::XmlRpcValue subscribed = callSelf("getSubscriptions", self_args);
  for (int i = 0; subscribed.getType() == XmlRpc::XmlRpcValue::TypeArray && i < subscribed.size(); ++i) {
    XmlRpc::XmlRpcValue a, r, publishers;
    a[0] = me;
    a[1] = subscribed[i][0];
    a[2] = subscribed[i][1];
    a[3] = api;
    if (!ros::master::execute("registerSubscriber", a, r, publishers, false)) continue;
    ++*subs;
    XmlRpc::XmlRpcValue u;  // as the master would: connect to the publishers it knows now
    u[0] = std::string("/master");
    u[1] = subscribed[i][0];
    u[2] = publishers;
    callSelf("publisherUpdate", u);
  }
  const std::string service_api =
      "rosrpc://" + ros::network::getHost() + ":" + std::to_string(ros::ConnectionManager::instance()->getTCPPort());
  for (const auto& s : services) {
    XmlRpc::XmlRpcValue a, r, p;
    a[0] = me;
    a[1] = s;
    a[2] = service_api;
    a[3] = api;
    if (ros::master::execute("registerService", a, r, p, false)) ++*srvs;
  }
}

}  // namespace master_watch_detail

/** Call first thing in main() (before ros::init is fine): the thread waits for the node to start. */
inline void watchMaster(double period_s = 2.0) {
  std::thread([period_s] {
    namespace d = master_watch_detail;
    while (!ros::isStarted()) {
      if (ros::isShuttingDown()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    int pid = d::masterPid();
    bool up = pid > 0;
    std::set<std::string> services = up ? d::myServices() : std::set<std::string>();
    std::string pending;  // logged one period after the master is back (see below)
    const auto period = std::chrono::duration<double>(period_s > 0.0 ? period_s : 2.0);
    while (ros::ok()) {
      std::this_thread::sleep_for(period);
      if (!ros::ok()) return;
      const int now = d::masterPid();
      if (now < 0) {
        // Not through rosconsole: roscpp's rosout appender takes the parameter mutex, which a
        // thread retrying a parameter call against the lost master holds while it logs
        // (a lock-order deadlock inside roscpp). Standard error is roslaunch's log anyway.
        if (up)
          std::fprintf(stderr,
                       "[ERROR] [%.6f]: %s: lost the ROS master at %s; existing connections go on, new ones "
                       "cannot be made until it is back\n",
                       ros::WallTime::now().toSec(), ros::this_node::getName().c_str(), ros::master::getURI().c_str());
        up = false;
        pending.clear();
        continue;
      }
      if (!pending.empty()) {  // the master has been back for a period: rosconsole is safe again
        ROS_WARN_STREAM(pending);
        pending.clear();
      }
      if (now != pid && pid > 0) {
        int pubs = 0, subs = 0, srvs = 0;
        d::registerAgain(services, &pubs, &subs, &srvs);
        pending = ros::this_node::getName() + ": the ROS master at " + ros::master::getURI() + " was restarted (pid " +
                  std::to_string(pid) + " -> " + std::to_string(now) + "): registered again " + std::to_string(pubs) +
                  " publishers, " + std::to_string(subs) + " subscribers, " + std::to_string(srvs) +
                  " services; the parameters of the old master are lost";
        std::fprintf(stderr, "[ WARN] [%.6f]: %s\n", ros::WallTime::now().toSec(), pending.c_str());
      } else if (!up) {
        pending = ros::this_node::getName() + ": the ROS master at " + ros::master::getURI() + " is back";
      }
      pid = now;
      up = true;
      const std::set<std::string> listed = d::myServices();
      if (!listed.empty()) services = listed;
    }
  }).detach();
}

}  // namespace vehicle_sims
