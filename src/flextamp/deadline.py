"""Service calls with a deadline, and SIGINT/SIGTERM that end the client at once.

rospy waits for a service's answer in a blocking recv without a timeout (a stopped server would
hold the client for ever), and its own signal handlers only mark the node shut down. Instead, the
client's main thread arms an interval timer around each call and handles SIGINT and SIGTERM by
raising. Both exceptions derive from BaseException, so that rospy's `except Exception` around its
recv lets them through."""
import signal
import threading


class DeadlinePassed(BaseException):
    """A service call did not answer in time."""


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived."""

    def __init__(self, signum):
        self.signum = signum
        super().__init__(signal.Signals(signum).name)


def _interrupt(signum, _frame):
    raise Interrupted(signum)


def _deadline(_signum, _frame):
    raise DeadlinePassed()


def raise_on_interrupts():
    """SIGINT and SIGTERM raise Interrupted in the main thread, also while it waits for a server."""
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, _interrupt)


def call(proxy, seconds, **request):
    """proxy(**request); DeadlinePassed when no answer came within `seconds` (the proxy is closed:
    its connection may hold half an answer). Outside the main thread, where signals cannot be
    handled, the call has no deadline."""
    if not seconds or threading.current_thread() is not threading.main_thread():
        return proxy(**request)
    previous = signal.signal(signal.SIGALRM, _deadline)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return proxy(**request)
    except DeadlinePassed:
        proxy.close()
        raise
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
