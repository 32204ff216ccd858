"""Peers that talk to PBS the way the seed team's own programs talk (LARobotics/LAR-MSL).

Written for PBS's tests from a reading of their code, not copied from it; each peer says which of
their files it behaves like. Only the Python standard library is used.

- GoRobot: the Go robot program (Player_YOLO/communication/communication.go for the report and
  the command socket, skills/skills.go for the command parser and the PID socket).
- WebotsV5: the Webots robot controller (Simulator/.../RobotControllerV5/: comms.py,
  RobotControllerV5.py, Robot.py): it reports only in a simulation step in which it received a
  command, and its message id counts simulation steps.
- SeedBaseStation: their base station's reading of a report and writing of a command
  (BaseStation/v15/Code/robot.py getInfo and sendInfo).

Ports follow their scheme, 20000 + B*1000 + A*100 + n*10 + d (B = 1 real robots, 2 Webots),
plus `offset`, which PBS's tests add to every port of the preset so that runs in parallel do not
meet.
"""

import decimal
import math
import random
import socket
import threading
import time

START_COMMAND = "[-1, -1, -1, -1, -1, -1, -1, -1]"


def go_float(x):
    """Go's fmt %v of a float64: the shortest digits that read back, in %e form when the
    decimal exponent is below -4 or at least 6 (strconv's 'g' with the shortest precision)."""
    if x == 0:
        return "-0" if math.copysign(1.0, x) < 0 else "0"
    sign = "-" if x < 0 else ""
    digits, exponent = decimal.Decimal(repr(abs(x))).normalize().as_tuple()[1:]
    digits = "".join(str(d) for d in digits)
    exp10 = len(digits) + exponent - 1
    if exp10 < -4 or exp10 >= 6:
        mantissa = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
        return "%s%se%s%02d" % (sign, mantissa, "-" if exp10 < 0 else "+", abs(exp10))
    if exponent >= 0:
        return sign + digits + "0" * exponent
    point = len(digits) + exponent
    if point > 0:
        return sign + digits[:point] + "." + digits[point:]
    return sign + "0." + "0" * (-point) + digits


def go_value(v):
    """%v of a Go int (Python int) or float64 (Python float)."""
    return str(v) if isinstance(v, int) else go_float(v)


def bind_udp(host, port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind((host, port))
    return s


class GoRobot:
    """communication.go: reports every 40 ms or more from 21n1 to the base station's 21n0
    (a connected UDP socket), commands read on 20n10 into a 1024-byte buffer and split on ", "
    (skills.go getCommandParameters); PID socket 3001n <-> 3000n (skills.go recieveCalibration:
    "68" answers the 77 gains, "69" saves, anything else is echoed whole, 1024 bytes with their
    NUL padding, and decoded; a set for skill 5 saves)."""

    def __init__(self, robot_id, base=1, offset=0, host="127.0.0.1", bs_host="127.0.0.1",
                 commit="a1b2c3d", start_up=False):
        self.id = robot_id
        self.commit = commit
        self.start_up = start_up  # before its vision runs: no team entries at all
        port = lambda a, b, d: 20000 + a * 1000 + b * 100 + robot_id * 10 + d + offset
        self.report = bind_udp(host, port(base, 0, 1))
        self.report.connect((bs_host, port(base, 0, 0)))
        self.command = bind_udp(host, port(0, base, 0))
        self.debug = bind_udp(host, 30010 + robot_id + offset)
        self.debug.connect((bs_host, 30000 + robot_id + offset))
        self.coms_test = 0
        self.last_send = None  # Go's zero time.Time
        self.commands = []     # (time, text as the Go robot's parser splits it)
        self.bad_commands = []  # what would crash their parser or read as 0
        self.saves = 0
        self.pid_sets = []
        self.sent = 0
        self.stop = threading.Event()
        self.threads = []

    def datagram(self, now):
        """encodeBstationMsg. The first report's period is the time since Go's zero time,
        which time.Sub saturates at 2^63 - 1 ns."""
        self.coms_test = (self.coms_test + 1) & 127
        if self.last_send is None:
            delta = float((2 ** 63 - 1) // 1000000)
        else:
            delta = float(int((now - self.last_send) * 1000))
        self.last_send = now
        k = self.sent
        ball = [152.53333333333333 + k % 7, -30.25, 87, -11, 155, 3]
        s = "[%s];[" % ",".join(go_value(v) for v in ball)
        team = [] if self.start_up else [
            [-420.3 + 0.125 * (k % 8), 110.0, 0, 90, 0, 0],   # itself: absolute, heading 90
            [230.0, -85.5, 60, 0, -20, 245],                  # a teammate it sees
        ]
        for entry in team:
            s += "[%s]," % ",".join(go_value(v) for v in entry)
        s += "];["
        for entry in [] if self.start_up else [[400.0, 120.75, 55, 0, 17, 417]]:
            s += "[%s]," % ",".join(go_value(v) for v in entry)
        esp = [24, 23, 90, 88, 97, 182, 40, -5, 270, 120, 118, 3, 4, 35, 0]
        s += "];[%s]" % ",".join(go_value(v) for v in esp)
        pc = [23, 51, 17, 48, -63, 33, self.commit, self.coms_test, delta]
        s += ";[%s]" % ",".join(v if isinstance(v, str) else go_value(v) for v in pc)
        return s

    def run_reports(self):
        while not self.stop.is_set():
            now = time.monotonic()
            if self.last_send is None or (now - self.last_send) * 1000 >= 40:
                try:
                    self.report.send(self.datagram(now).encode())
                    self.sent += 1
                except ConnectionRefusedError:
                    pass  # the base station is not up yet (an ICMP error reported late)
            time.sleep(0.002)

    def parse_command(self, text):
        """skills.go getCommandParameters: split on ", ", the first part split on "[", the
        eighth on "]"; strconv.Atoi of each (a failure reads as 0)."""
        parts = text.split(", ")
        if len(parts) < 8:
            self.bad_commands.append(("fewer than 8 parts: their parser panics", text))
            return None
        values = [parts[0].split("[")[1]] + parts[1:7] + [parts[7].split("]")[0]]
        try:
            return [int(v) for v in values]
        except ValueError:
            self.bad_commands.append(("not an integer: Go reads 0", text))
            return None

    def run_commands(self):
        self.command.settimeout(0.05)
        while not self.stop.is_set():
            try:
                data, _ = self.command.recvfrom(1024)
            except socket.timeout:
                continue
            buffer = data + b"\0" * (1024 - len(data))  # their receive buffer
            text = buffer.decode("utf8", "replace")
            values = self.parse_command(text)
            if values is not None:
                self.commands.append((time.monotonic(), values))

    def gains_text(self):
        # SendPIDvalues: "[%v,...,%v]", 77 float64s, no spaces.
        gains = [0.045 + 0.5 * i for i in range(77)]
        return "[" + ",".join(go_float(g) for g in gains) + "]"

    def run_debug(self):
        self.debug.settimeout(0.05)
        while not self.stop.is_set():
            try:
                data = self.debug.recv(1024)
            except (socket.timeout, ConnectionRefusedError):
                continue
            buffer = data + b"\0" * (1024 - len(data))
            if buffer[0] == 54 and buffer[1] == 56:  # "68"
                self.debug.send(self.gains_text().encode())
            elif buffer[0] == 54 and buffer[1] == 57:  # "69"
                self.saves += 1
            else:
                self.debug.send(buffer)  # the echo: the whole buffer, NULs and all
                parts = buffer.decode("utf8", "replace").split(", ")
                skill = int(parts[0].split("[")[0])
                self.pid_sets.append(skill)
                if skill == 5:
                    self.saves += 1

    def start(self):
        for target in (self.run_reports, self.run_commands, self.run_debug):
            t = threading.Thread(target=target, daemon=True)
            t.start()
            self.threads.append(t)

    def close(self):
        self.stop.set()
        for t in self.threads:
            t.join()
        for s in (self.report, self.command, self.debug):
            s.close()

    def skill_commands(self):
        """The commands it received that carry a skill (not the start command)."""
        return [(t, v) for t, v in self.commands if 0 <= v[0] < 8]


class WebotsV5:
    """RobotControllerV5: one simulation step a millisecond; each step builds the status
    (Robot.getInfo, the message id counts steps) and drains the command socket 20000 + B*100 +
    n*10 (comms.getMessage); only when a command arrived in that step is the status sent, from
    22n1 to 22n0. A command is read by removing '[', ']' and spaces and calling float() on each
    element; a skill of -1 (the start command) keeps the previous packet (STOP at first)."""

    def __init__(self, robot_id, offset=0, robots_in_view=False, host="127.0.0.1"):
        self.id = robot_id
        self.robots_in_view = robots_in_view
        b, a = 2, 0
        self.to_bs = ("localhost", 20000 + b * 1000 + a * 100 + robot_id * 10 + 0 + offset)
        self.send_socket = bind_udp("localhost", 20000 + b * 1000 + a * 100 + robot_id * 10 + 1
                                    + offset)
        self.recv_socket = bind_udp("localhost", 20000 + a * 1000 + b * 100 + robot_id * 10
                                    + offset)
        self.recv_socket.setblocking(False)
        self.send_socket.setblocking(False)
        self.comm_id = 0
        self.position = [-3.0 + robot_id, 1.5, 0.07]  # metres, as Webots gives it
        self.orientation = 30 * robot_id - 90          # degrees, an int (rot2eul .astype(int))
        self.ball = [1.0, -2.0, 0.0]
        self.packet = [0, 0, 0, 0, 0, 0, 0, 0]
        self.commands = []      # (time, floats) of every command with a skill
        self.starts = 0
        self.sent = 0
        self.stop = threading.Event()
        self.thread = None
        self.rng = random.Random(robot_id)

    @staticmethod
    def relative(x_robot, y_robot, x, y, alpha):
        """Robot.convertAbsoluteToRelative: the point in the robot's frame (x to its left,
        y forward) after a rotation by 180 - alpha degrees; a list of 7."""
        dx, dy = x - x_robot, y - y_robot
        a = math.radians(alpha)
        xr = math.cos(a) * dy - math.sin(a) * dx
        yr = math.sin(a) * dy + math.cos(a) * dx
        return [xr, yr, 0, 0, 0, 0, 0]

    def info(self):
        noise = lambda: self.rng.uniform(-1, 1)
        me = [round(self.position[0], 2) * 100 + noise(), round(self.position[1], 2) * 100
              + noise(), 0, self.orientation, 0, 0]
        ball = self.relative(me[0], me[1], round(self.ball[0], 2) * 100 + noise(),
                             round(self.ball[1], 2) * 100 + noise(), me[3])
        ball[2], ball[3], ball[4], ball[5] = 40, -1, -1, 0
        buddies, opponents = [], []
        if self.robots_in_view:
            buddies = [self.relative(me[0], me[1], 250.0 + noise(), -120.0 + noise(), me[3])]
            opponents = [self.relative(me[0], me[1], x + noise(), y + noise(), me[3])
                         for x, y in ((300.0, 200.0), (-150.0, 50.0))]
        team = "[" + "".join(str(e) + "," for e in [me] + buddies) + "]"
        opp = "[" + "".join(str(e) + "," for e in opponents) + "]"
        esp = [14, -100, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14]
        pc = [20, 30, 40, 50, 60, self.comm_id, "2f2fLG", self.comm_id, self.comm_id]
        self.comm_id = (self.comm_id + 1) % 128
        return str(ball) + ";" + team + ";" + opp + ";" + str(esp) + ";" + str(pc)

    def step(self):
        info = self.info()
        message = None
        while True:
            try:
                message, _ = self.recv_socket.recvfrom(1024)
            except BlockingIOError:
                break
        if message is None:
            return
        fields = message.decode("utf8", "strict").replace("[", "").replace("]", "")
        values = [float(v) for v in fields.replace(" ", "").split(",")]
        self.send_socket.sendto(info.encode(), self.to_bs)
        self.sent += 1
        if values[0] == -1:
            self.starts += 1
            return
        self.packet = values
        self.commands.append((time.monotonic(), values))

    def run(self):
        while not self.stop.is_set():
            self.step()
            time.sleep(0.001)

    def start(self):
        self.thread = threading.Thread(target=self.run, daemon=True)
        self.thread.start()

    def close(self):
        self.stop.set()
        if self.thread:
            self.thread.join()
        self.send_socket.close()
        self.recv_socket.close()

    def skill_commands(self):
        return list(self.commands)

    @staticmethod
    def cover_target(packet):
        """Robot.COVER on a received Cover packet: the point a6 / 100 of the way from (a1, a2)
        to (a3, a4), in metres (the field scale factors are 1 on their 22 x 14 m field)."""
        x1, y1, x2, y2, _, frac = [v / 100 for v in packet[1:7]]
        dist = math.hypot(x2 - x1, y2 - y1)
        ang = math.atan2(x2 - x1, y2 - y1)
        return x1 + dist * frac * math.sin(ang), y1 + dist * frac * math.cos(ang)


class SeedBaseStation:
    """robot.py: one Robot per id with its three sockets (B = 2: the simulator's ports), getInfo
    reading every report the way their base station does (float() almost everywhere, int() on the
    loop time, the id and the comms period) and sendInfo writing a packet (metres times 100 when
    below 100, then int())."""

    def __init__(self, robot_ids, offset=0, host="127.0.0.1", robot_host="127.0.0.1"):
        self.robots = {}
        for n in robot_ids:
            r = {"id": n, "position": [-8.7, -7.4, 0, 0, 0, 0], "orientation": 0,
                 "messages": 0, "errors": [], "ids": set(), "last": None}
            r["rfr"] = bind_udp(host, 22000 + n * 10 + offset)
            r["s2r"] = bind_udp(host, 20200 + n * 10 + 1 + offset)
            r["rfr"].setblocking(False)
            r["to_robot"] = (robot_host, 20200 + n * 10 + offset)
            self.robots[n] = r

    @staticmethod
    def parse(r, text):
        """getInfo's reading of one datagram; raises what their code would raise."""
        info = text.replace(" ", "").split(";")
        ball = [float(num) / 100 for num in info[0].replace("[", "").replace("]", "").split(",")]
        team = info[1].replace("[", "")[0:-1].split("],")
        if team[0] != "":
            r["position"] = [float(num) for num in team[0].replace("[", "").replace("]", "")
                             .split(",")]
            r["position"][0] /= 100
            r["position"][1] /= 100
            r["orientation"] = r["position"][3]
        for mate in team[1:]:
            if mate != "":
                mate = mate.split(",")
                float(mate[0]) / 100, float(mate[1]) / 100
        handler = ball[5] * 100
        opponents = info[2].replace("[", "")[:-1].split("],")
        for o in opponents:
            if o != "":
                values = [float(num) for num in o.split(",")]
                values[0] / 100, values[1] / 100, values[2]
        if len(info[3]) > 0:
            esp = [float(num) for num in
                   info[3].replace("[", "").replace("]", "").replace(";", "").split(",")]
            esp[14]
        if len(info[4]) > 0:
            pc = info[4].replace("[", "").replace("]", "").replace(";", "").split(",")
            float(pc[0]), float(pc[1]), float(pc[2]), float(pc[3])
            round(float(pc[4]))
            int(pc[5])
            r["commit"] = str(pc[6].replace("\"", "").replace("'", ""))
            r["ids"].add(int(pc[7]))
            int(pc[8])
        return ball, handler

    def receive(self):
        for r in self.robots.values():
            while True:
                try:
                    data, _ = r["rfr"].recvfrom(1024)
                except BlockingIOError:
                    break
                r["messages"] += 1
                r["last"] = data.decode("utf8", "strict")
                try:
                    self.parse(r, r["last"])
                except Exception as e:  # their getInfo prints what it catches
                    r["errors"].append("%s: %r" % (type(e).__name__, r["last"]))

    @staticmethod
    def packet_text(packet):
        """sendInfo: positions below 100 (metres) times 100, every element int()."""
        scaled = {1: (1, 2, 4, 5), 2: (1, 2), 3: (1, 2, 4, 5), 4: (1, 2), 5: (1, 2, 3, 4, 5, 6),
                  6: (1, 2), 7: (1, 2)}
        temp = list(packet)
        for i in scaled.get(packet[0], ()):
            if packet[i] < 100:
                temp[i] *= 100
        return str([int(x) for x in temp])

    def send(self, n, packet):
        r = self.robots[n]
        r["s2r"].sendto(self.packet_text(packet).encode(), r["to_robot"])

    def close(self):
        for r in self.robots.values():
            r["rfr"].close()
            r["s2r"].close()
