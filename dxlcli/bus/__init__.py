"""The bus client: ports and transactions. Works on raw addresses; never imports registry."""

from dxlcli.bus.client import DEFAULT_RETRIES, BroadcastResult, Bus, PingReply, RoundTrip, raise_for_status
from dxlcli.bus.ports import PortInfo, adapter_latency_s, is_network_url, latency_timer_ms, list_ports, open_port, pick_default_port

__all__ = [
    "DEFAULT_RETRIES",
    "BroadcastResult",
    "Bus",
    "PingReply",
    "PortInfo",
    "RoundTrip",
    "adapter_latency_s",
    "is_network_url",
    "latency_timer_ms",
    "list_ports",
    "open_port",
    "pick_default_port",
    "raise_for_status",
]
