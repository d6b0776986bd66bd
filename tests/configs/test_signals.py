"""Signals held while compiled code runs (config.errors.DeferredInterrupts): raised between calls."""

import os
import signal

import pytest

from config.errors import DeferredInterrupts, Terminated

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset


def _deliver(signum):
    os.kill(os.getpid(), signum)


def test_a_signal_in_the_block_waits_for_the_check_and_then_raises():
    before, ran = signal.getsignal(signal.SIGINT), []
    with pytest.raises(KeyboardInterrupt):
        with DeferredInterrupts() as stop:
            _deliver(signal.SIGINT)
            ran.append("the work after the signal")  # a compiled solve polling signals sees no error
            assert stop.pending == signal.SIGINT
            stop.check()
            ran.append("after the check")
    assert ran == ["the work after the signal"]
    assert signal.getsignal(signal.SIGINT) is before  # the handlers are restored


def test_sigterm_is_terminated_and_a_second_signal_raises_at_once():
    with pytest.raises(Terminated):
        with DeferredInterrupts():
            _deliver(signal.SIGTERM)  # leaving the block checks
    with pytest.raises(KeyboardInterrupt):
        with DeferredInterrupts() as stop:
            _deliver(signal.SIGINT)
            _deliver(signal.SIGINT)  # a solve that never returns: the second Ctrl-C stops it
            stop.pending = "not reached"
    with DeferredInterrupts() as stop:  # nothing received: nothing raised
        stop.check()


def test_an_ignored_signal_stays_ignored():
    """A sweep's worker ignores Ctrl-C (its driver handles it): the block must not start raising it."""
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        with DeferredInterrupts() as stop:
            _deliver(signal.SIGINT)
            assert stop.pending is None
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, old)
