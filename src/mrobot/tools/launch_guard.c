/*
 * mrobot_launch_guard: runs a launcher (roslaunch, rostest, roscore) so that no process it
 * started outlives it, however it ends.
 *
 * roslaunch starts every node, rosmaster and rosout in a session of its own (setsid), so when
 * roslaunch is killed with SIGKILL nothing signals them: Debian's rosmaster and rosout run on,
 * orphaned (our own nodes follow their parent, vehicle_sims/process_lifetime.h, theirs do not).
 * The guard makes itself a child subreaper (PR_SET_CHILD_SUBREAPER): every orphan of the
 * launcher's process tree is re-parented to it rather than to init. When the launcher exits,
 * for whatever reason, the guard sends SIGTERM to every child it still has (process group
 * included), waits up to the grace time, sends SIGKILL to what is left, and exits only when it
 * has no child left, with the launcher's exit status (128 + signal if it was killed).
 *
 * SIGINT, SIGTERM and SIGHUP sent to the guard are passed on to the launcher, so that stopping
 * the guard stops the launch cleanly (roslaunch's own SIGINT shutdown, rosbag closes its bag).
 * If the guard itself is killed, the launcher gets SIGTERM (PR_SET_PDEATHSIG) and shuts down.
 *
 * Usage: mrobot_launch_guard [--grace SECONDS] [--] COMMAND [ARGS...]   (default grace 10 s)
 * Linux only.
 */
#define _GNU_SOURCE  // NOLINT(bugprone-reserved-identifier): glibc's feature-test macro
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static volatile sig_atomic_t g_launcher = 0;

static void forward(int sig) {
  if (g_launcher > 0) kill((pid_t)g_launcher, sig);
}

/* Children of this process as listed in /proc (the orphans re-parented to us included). */
static int childPids(pid_t* out, int cap) {
  DIR* d = opendir("/proc");
  if (!d) return 0;
  const pid_t self = getpid();
  int n = 0;
  struct dirent* e;
  while ((e = readdir(d)) != NULL && n < cap) {
    char* end = NULL;
    const long pid = strtol(e->d_name, &end, 10);
    if (pid <= 0 || *end != '\0') continue;
    char path[64], buf[512];
    snprintf(path, sizeof path, "/proc/%ld/stat", pid);
    FILE* f = fopen(path, "r");
    if (!f) continue;
    const size_t len = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[len] = '\0';
    /* the command name (field 2) may hold spaces and parentheses: fields resume after the last ')' */
    const char* p = strrchr(buf, ')');
    char state = 0;
    long ppid = 0;
    if (p && sscanf(p + 1, " %c %ld", &state, &ppid) == 2 && ppid == (long)self && state != 'Z') out[n++] = (pid_t)pid;
  }
  closedir(d);
  return n;
}

/* Sends sig to each child (and its process group) not yet in sent[]; records it there. */
static void signalChildren(int sig, pid_t* sent, int* nsent, int cap) {
  pid_t pids[4096];
  const int n = childPids(pids, 4096);
  for (int k = 0; k < n; ++k) {
    int seen = 0;
    for (int j = 0; j < *nsent && !seen; ++j) seen = sent[j] == pids[k];
    if (seen) continue;
    const pid_t pgid = getpgid(pids[k]);
    if (pgid == pids[k]) kill(-pgid, sig); /* a node's own group: its helpers too */
    kill(pids[k], sig);
    if (*nsent < cap) sent[(*nsent)++] = pids[k];
  }
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Reaps every exited child; returns 1 when no child is left. */
static int reapAll(void) {
  for (;;) {
    const pid_t r = waitpid(-1, NULL, WNOHANG);
    if (r > 0) continue;
    if (r < 0 && errno == ECHILD) return 1;
    return 0;
  }
}

/* Reads [--grace SECONDS] [--]; returns the index of COMMAND in argv, or -1 after printing
 * the error. */
static int parseArgs(int argc, char** argv, double* grace_s) {
  int i = 1;
  if (i + 1 < argc && strcmp(argv[i], "--grace") == 0) {
    char* end = NULL;
    *grace_s = strtod(argv[i + 1], &end);
    if (end == argv[i + 1] || *end != '\0' || !(*grace_s >= 0.0 && *grace_s <= 3600.0)) {
      fprintf(stderr, "mrobot_launch_guard: --grace: expected seconds in [0, 3600], got '%s'\n", argv[i + 1]);
      return -1;
    }
    i += 2;
  }
  if (i < argc && strcmp(argv[i], "--") == 0) ++i;
  if (i >= argc) {
    fprintf(stderr, "usage: mrobot_launch_guard [--grace SECONDS] [--] COMMAND [ARGS...]\n");
    return -1;
  }
  return i;
}

/* Forks and execs the launcher (it gets SIGTERM if the guard dies) and installs the handlers
 * that forward SIGINT, SIGTERM and SIGHUP to it; returns its pid, or -1. */
static pid_t startLauncher(char** command) {
  /* block the forwarded signals until the handlers know the launcher's pid */
  sigset_t fwd, old;
  sigemptyset(&fwd);
  sigaddset(&fwd, SIGINT);
  sigaddset(&fwd, SIGTERM);
  sigaddset(&fwd, SIGHUP);
  sigprocmask(SIG_BLOCK, &fwd, &old);
  const pid_t guard = getpid();
  const pid_t child = fork();
  if (child < 0) {
    perror("mrobot_launch_guard: fork");
    return -1;
  }
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != guard) _exit(127); /* the guard died before the prctl */
    sigprocmask(SIG_SETMASK, &old, NULL);
    execvp(command[0], command);
    fprintf(stderr, "mrobot_launch_guard: cannot run '%s': %s\n", command[0], strerror(errno));
    _exit(127);
  }
  g_launcher = child;
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = forward;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGHUP, &sa, NULL);
  sigprocmask(SIG_SETMASK, &old, NULL);
  return child;
}

/* Waits for the launcher (reaping the orphans that exit meanwhile); returns its exit status
 * (128 + signal if it was killed), or -1 if waiting failed. */
static int waitLauncher(pid_t child) {
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(-1, &status, 0);
    if (r == child) break;
    if (r < 0 && errno != EINTR) {
      perror("mrobot_launch_guard: waitpid");
      return -1;
    }
  }
  g_launcher = 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/* The launcher is gone: nothing it started may stay. As roslaunch does: SIGINT (a clean
 * shutdown: rosbag closes its bag), SIGTERM after the grace time, SIGKILL 2 s later. Orphans
 * of the orphans arrive here too and get the signal of the phase they arrive in. */
static void stopOrphans(double grace_s, const char* launcher, int rc) {
  if (reapAll()) return;
  pid_t pids[4096];
  const int left = childPids(pids, 4096);
  if (left > 0)
    fprintf(stderr, "mrobot_launch_guard: '%s' ended (status %d) and left %d process(es): stopping them\n", launcher,
            rc, left);
  const int sigs[3] = {SIGINT, SIGTERM, SIGKILL};
  const double waits[3] = {grace_s, 2.0, 1e9};
  for (int phase = 0; phase < 3; ++phase) {
    static pid_t sent[4096];
    int nsent = 0;
    const double deadline = now() + waits[phase];
    while (!reapAll() && now() < deadline) {
      signalChildren(sigs[phase], sent, &nsent, 4096);
      usleep(50000);
    }
    if (reapAll()) break;
  }
}

int main(int argc, char** argv) {
  double grace_s = 10.0;
  const int i = parseArgs(argc, argv, &grace_s);
  if (i < 0) return 2;
  if (prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) {
    perror("mrobot_launch_guard: PR_SET_CHILD_SUBREAPER");
    return 2;
  }
  const pid_t child = startLauncher(argv + i);
  if (child < 0) return 2;
  const int rc = waitLauncher(child);
  if (rc < 0) return 2;
  stopOrphans(grace_s, argv[i], rc);
  return rc;
}
