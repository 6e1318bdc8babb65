"""Byte-for-byte agreement with ROBOTIS' official Python SDK (dynamixel-sdk).

The SDK builds its packets and writes them to a port object; a recording port
captures them. Replies we encode are fed back so the SDK's parser must accept
them. One known SDK bug is asserted rather than copied: its txPacket drops the
result of its own byte stuffing.
"""

import dynamixel_sdk as sdk

from dxlcli.protocol import builders as b, encode, encode_fast_reply
from tests import vectors as v


class RecordingPort:
    """Stands in for dynamixel_sdk.PortHandler: records writes, serves canned replies."""

    def __init__(self, reply: bytes = b"") -> None:
        self.written = []
        self.reply = bytearray(reply)
        self.is_using = False
        self.baudrate = 1_000_000
        self.tx_time_per_byte = 0.01

    def clearPort(self):
        pass

    def writePort(self, packet):
        self.written.append(bytes(packet))
        return len(packet)

    def readPort(self, length):
        chunk = bytes(self.reply[:length])
        del self.reply[:length]
        return chunk

    def getBytesAvailable(self):
        return len(self.reply)

    def setPacketTimeout(self, packet_length):
        pass

    def setPacketTimeoutMillis(self, msec):
        pass

    def isPacketTimeout(self):
        return True

    def getBaudRate(self):
        return self.baudrate


PH = sdk.PacketHandler(2.0)


def sent(action, reply=b""):
    port = RecordingPort(reply)
    action(port)
    return port.written[0]


def le(value, size):
    return list(value.to_bytes(size, "little"))


def test_single_device_instructions_match():
    assert sent(lambda p: PH.ping(p, 1)) == encode(b.ping(1))
    assert sent(lambda p: PH.readTxRx(p, 1, 132, 4)) == encode(b.read(1, 132, 4))
    assert sent(lambda p: PH.write4ByteTxRx(p, 1, 116, 512)) == encode(b.write(1, 116, bytes(le(512, 4))))
    assert sent(lambda p: PH.write2ByteTxOnly(p, 7, 32, 160)) == encode(b.write(7, 32, bytes(le(160, 2))))
    assert sent(lambda p: PH.write1ByteTxRx(p, 3, 64, 1)) == encode(b.write(3, 64, b"\x01"))
    assert sent(lambda p: PH.regWriteTxRx(p, 1, 104, 4, le(200, 4))) == encode(b.reg_write(1, 104, bytes(le(200, 4))))
    assert sent(lambda p: PH.action(p, 1)) == encode(b.action(1))
    assert sent(lambda p: PH.reboot(p, 1)) == encode(b.reboot(1))
    assert sent(lambda p: PH.clearMultiTurn(p, 1)) == encode(b.clear_multi_turn(1))
    for option in (0xFF, 0x01, 0x02):
        assert sent(lambda p: PH.factoryReset(p, 5, option)) == encode(b.factory_reset(5, option))
    assert sent(lambda p: PH.broadcastPing(p)) == encode(b.ping(254)) == v.PING_BROADCAST


def test_group_instructions_match():
    def sync_read(port, fast=False):
        group = sdk.GroupSyncRead(port, PH, 132, 4)
        group.addParam(1)
        group.addParam(2)
        group.fastSyncReadTxPacket() if fast else group.txPacket()

    assert sent(sync_read) == encode(b.sync_read(132, 4, [1, 2])) == v.SYNC_READ_132_4_1_2
    assert sent(lambda p: sync_read(p, fast=True)) == encode(b.fast_sync_read(132, 4, [1, 2]))

    def sync_write(port):
        group = sdk.GroupSyncWrite(port, PH, 116, 4)
        group.addParam(1, le(150, 4))
        group.addParam(2, le(170, 4))
        group.txPacket()

    assert sent(sync_write) == v.SYNC_WRITE_116_4

    def bulk_read(port, fast=False):
        group = sdk.GroupBulkRead(port, PH)
        group.addParam(1, 144, 2)
        group.addParam(2, 146, 1)
        group.fastBulkReadTxPacket() if fast else group.txPacket()

    assert sent(bulk_read) == encode(b.bulk_read([(1, 144, 2), (2, 146, 1)])) == v.BULK_READ
    assert sent(lambda p: bulk_read(p, fast=True)) == encode(b.fast_bulk_read([(1, 144, 2), (2, 146, 1)]))

    def bulk_write(port):
        group = sdk.GroupBulkWrite(port, PH)
        group.addParam(1, 32, 2, le(160, 2))
        group.addParam(2, 31, 1, le(80, 1))
        group.txPacket()

    assert sent(bulk_write) == v.BULK_WRITE


def test_sdk_accepts_our_replies():
    port = RecordingPort(encode(b.ping_reply(1, 1030, 38)))
    model, result, error = PH.ping(port, 1)
    assert (model, result, error) == (1030, sdk.COMM_SUCCESS, 0)
    port = RecordingPort(encode(b.status(1, 0, bytes(le(166, 4)))))
    value, result, error = PH.read4ByteTxRx(port, 1, 132)
    assert (value, result) == (166, sdk.COMM_SUCCESS)
    port = RecordingPort(encode(b.status(1, 0x07)))
    result, error = PH.write1ByteTxRx(port, 1, 64, 1)
    assert (result, error) == (sdk.COMM_SUCCESS, 0x07)


def test_sdk_reads_our_fast_sync_reply():
    reply = encode_fast_reply([(1, 0, bytes(le(166, 4))), (2, 0, bytes(le(2079, 4)))])
    port = RecordingPort(reply)
    group = sdk.GroupSyncRead(port, PH, 132, 4)
    group.addParam(1)
    group.addParam(2)
    assert group.fastSyncRead() == sdk.COMM_SUCCESS
    assert group.getData(1, 132, 4) == 166 and group.getData(2, 132, 4) == 2079


def test_sdk_drops_its_own_stuffing_we_do_not():
    data = [0xFF, 0xFF, 0xFD, 0x00]
    theirs = sent(lambda p: PH.writeTxOnly(p, 1, 116, 4, data))
    ours = encode(b.write(1, 116, bytes(data)))
    # The SDK sends the params unstuffed: a receiver would see a header inside the packet.
    assert theirs == bytes.fromhex("FF FF FD 00 01 09 00 03 74 00 FF FF FD 00") + theirs[-2:]
    assert ours == bytes.fromhex("FF FF FD 00 01 0A 00 03 74 00 FF FF FD FD 00") + ours[-2:]
    assert theirs != ours
