"""The XMPP transport end to end: a private prosody, the real ``dialogs xmpp`` bot, a slixmpp user client."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from xmpp_harness import ChatClient, Prosody, wait_until

HERE = Path(__file__).parent
SCENARIO = HERE.parent / "browser" / "bananas.yaml"   # figure 5.6: a yellow and a green banana
DIALOGS = Path(sys.executable).with_name("dialogs")


# A real prosody and openssl (system packages): under CI=true their absence fails the test.
pytestmark = [pytest.mark.needs("prosody", "prosodyctl", "openssl"), pytest.mark.slow]


@pytest.fixture(scope="module")
def prosody(tmp_path_factory):
    server = Prosody(tmp_path_factory.mktemp("prosody"))
    try:
        yield server
    finally:
        server.stop()


class Bot:
    """``dialogs xmpp`` as a child process, its log in a file; always stopped."""

    def __init__(self, tmp: Path, prosody, jid: str, password: str, allow: list[str], scenario: Path = SCENARIO,
                 extra: tuple[str, ...] = ()):
        password_file = tmp / "robot.password"
        password_file.write_text(password + "\n")   # the trailing newline must be ignored
        self.log_path = tmp / "bot.log"
        env = {k: v for k, v in os.environ.items() if k != "SSL_CERT_FILE"}
        with open(self.log_path, "ab") as out:
            self.process = subprocess.Popen(
                [str(DIALOGS), "xmpp", "--jid", jid, "--password-file", str(password_file),
                 "--server", f"127.0.0.1:{prosody.port}", "--ca-file", str(prosody.ca_file),
                 "--allow", *allow, "--scenario", str(scenario), *extra],
                stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT, env=env, start_new_session=True)

    def log(self) -> str:
        return self.log_path.read_text(errors="replace") if self.log_path.exists() else ""

    def wait_online(self, times: int = 1, timeout: float = 120) -> None:
        def online():
            if self.process.poll() is not None:
                raise RuntimeError(f"dialogs xmpp exited with {self.process.returncode}:\n{self.log()}")
            return self.log().count("online as ") >= times
        wait_until(online, timeout, f"the bot to log in ({times})", interval=0.2)

    def stop(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGTERM)
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait(timeout=10)


@pytest.fixture
def accounts(prosody):
    robot = prosody.register("jido", "robot-pw")
    tom = prosody.register("tom", "tom-pw")
    eve = prosody.register("eve", "eve-pw")
    prosody.start()
    return {"robot": (robot, "robot-pw"), "tom": (tom, "tom-pw"), "eve": (eve, "eve-pw")}


def test_chat_with_clarification_strangers_and_server_restart(prosody, accounts, tmp_path):
    robot, robot_pw = accounts["robot"]
    bot = Bot(tmp_path, prosody, robot, robot_pw, allow=[accounts["tom"][0] + "=human"])   # JID=SPEAKER
    clients: list[ChatClient] = []
    try:
        bot.wait_online()
        tom = ChatClient(*accounts["tom"], prosody.port, prosody.ca_file)
        clients.append(tom)
        eve = ChatClient(*accounts["eve"], prosody.port, prosody.ca_file)
        clients.append(eve)

        # The clarification loop as ordinary chat messages.
        question = tom.ask(robot, "The banana is good.")
        assert "yellow" in question and "green" in question and question.endswith("?"), question
        assert "human: 'The banana is good.'" in bot.log()   # tom's messages go to the session of speaker human
        ack = tom.ask(robot, "The green one.")
        assert ack != question and not ack.endswith("?"), ack
        assert tom.ask(robot, "Is the green banana good?").lower().startswith("yes"), "the answer was not stored"

        # A JID not in --allow gets no answer, and the bot says so in its log.
        eve.say(robot, "Is the green banana good?")
        with pytest.raises(TimeoutError):
            eve.next_reply(timeout=5)
        assert f"ignored a message from {accounts['eve'][0]}" in bot.log()

        # The server restarts: the bot logs in again by itself and goes on with the same dialogue.
        for client in clients:
            client.close()
        clients.clear()
        prosody.restart()
        bot.wait_online(times=2, timeout=90)
        tom = ChatClient(*accounts["tom"], prosody.port, prosody.ca_file)
        clients.append(tom)
        assert tom.ask(robot, "Is the green banana good?").lower().startswith("yes")
        assert "Traceback" not in bot.log(), bot.log()
    finally:
        for client in clients:
            client.close()
        bot.stop()
        prosody.stop()
    assert bot.process.returncode is not None
