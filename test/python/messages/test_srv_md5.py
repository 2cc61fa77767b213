"""The generated service types must carry Kautham's md5sums, so Kautham clients can call us."""
import importlib

import pytest

# Kautham's own md5sums (and the original FF service's), by srv type.
KAUTHAM_MD5 = {
    "AddObstacle": "4da5120372fca6027812e2748b8f31f6",
    "AddRobot": "cd3e6627dc1126b5a84d0fb3747c15da",
    "AttachObstacle2RobotLink": "3b8dadbb9d02490f16b347c62ef2b42f",
    "CheckCollision": "ad4034f84ce02f1ce2f57f1295b75aa7",
    "ClearSampleSet": "003b81baa95ab323fc1ddf3c7d0bee81",
    "CloseProblem": "d41d8cd98f00b204e9800998ecf8427e",
    "Connect": "e15133a50988a62627c2a009b2a0334f",
    "DetachObstacle": "050211f0969742f55103ccc5b337e3c6",
    "FindIK": "28aa1a5b92b36c2d56f5a61a37f34359",
    "GetLastPlanComputationTime": "be5310e7aa4c90cdee120add91648cee",
    "GetNumEdges": "54b3c80efd6fae6e6ffff8a4b9facd69",
    "GetNumVertices": "54b3c80efd6fae6e6ffff8a4b9facd69",
    "GetObstaclesNames": "bd730cab3a6cabbf4ee57a29339aedd6",
    "GetPath": "3eb38c03362ca922ecc4aed737aeab07",
    "LoadObstacles": "2b54a47317781c3a4f8d6e59bbb02540",
    "LoadRobots": "168e8d2537b37c407c80bcd76420b12b",
    "ObsPos": "8717ba0e182c5c6dff2cfe96da1b75ad",
    "OpenProblem": "c60ad7e88ffb07d87f2d90fab0a96706",
    "OpenProblemStream": "f1b18219c49a144f09b5eeb68c6dc119",
    "PathDofNames": "0b1b597f70f6083f9d4f74d3f31b3604",
    "ProblemOpened": "003b81baa95ab323fc1ddf3c7d0bee81",
    "RemoveObstacle": "050211f0969742f55103ccc5b337e3c6",
    "RemoveRobot": "78de84fe6cf9abb719ebadece1aaca39",
    "RobPos": "45adbb6689bd155a3079120dee5a8d20",
    "SetDefaultRobControls": "b159fe2f0c57653b71c6e33b23ba4f36",
    "SetFixedObsControls": "003b81baa95ab323fc1ddf3c7d0bee81",
    "SetGoal": "16f49ae62b5ab7a74082e92a38db2489",
    "SetInit": "f934e3a24582141264303506bb07b80d",
    "SetInitObs": "568a1ace662857bb749c086519c0e1ab",
    "SetObsControls": "3e92b278751cc2f940a8c3b100059169",
    "SetObsControlsStream": "3e92b278751cc2f940a8c3b100059169",
    "SetObstaclesConfig": "9287d4cd9e206a65548b15895e2aa046",
    "SetPlanner": "27e250d0b4007fed97ea34778d6d7442",
    "SetPlannerByName": "86e89ae99d78051f082ee98c1cba0707",
    "SetPlannerParameter": "db3d47242da6be745fd074d8145bfa61",
    "SetPlannerStream": "27e250d0b4007fed97ea34778d6d7442",
    "SetQuery": "b159fe2f0c57653b71c6e33b23ba4f36",
    "SetRobControls": "70a7c4a4236b2afb69f24ca18116c470",
    "SetRobControlsNoQuery": "13e84ac8e91f4ef7f33897da41879a64",
    "SetRobControlsStream": "70a7c4a4236b2afb69f24ca18116c470",
    "SetRobotsConfig": "8b33b3284ac01e3e8624765ae17cf0e9",
    "Solve": "003b81baa95ab323fc1ddf3c7d0bee81",
    "VisualizeScene": "96b03b312717c33ae6c6e0f19543b5bb",
    "Plan": "05b1f12809d3b8805ad6576963b33724",
}
MSG_MD5 = {
    "fVector": "05b3ad5113715ae3bf7f96db2f38f780",
    "robconf": "cf25f1042ea0c096c3ff932a6d20a16f",
}


@pytest.mark.parametrize("srv_type", sorted(KAUTHAM_MD5))
def test_service_md5_matches_kautham(srv_type):
    module = importlib.import_module("flextamp.srv")
    assert getattr(module, srv_type)._md5sum == KAUTHAM_MD5[srv_type]


@pytest.mark.parametrize("msg_type", sorted(MSG_MD5))
def test_message_md5_matches_kautham(msg_type):
    module = importlib.import_module("flextamp.msg")
    assert getattr(module, msg_type)._md5sum == MSG_MD5[msg_type]
