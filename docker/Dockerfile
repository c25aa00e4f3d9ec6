# zenoqi: one image for the router and the four services (docker/compose.yaml picks the command).
FROM python:3.11-slim

# OSMesa: MuJoCo renders pictures offscreen without a GPU or a display
RUN apt-get update \
 && apt-get install -y --no-install-recommends libosmesa6 libgl1 \
 && rm -rf /var/lib/apt/lists/*
ENV MUJOCO_GL=osmesa PYOPENGL_PLATFORM=osmesa PYTHONUNBUFFERED=1

WORKDIR /opt/zenoqi
COPY pyproject.toml README.md ./
COPY shared_memory shared_memory
COPY robot_sim robot_sim
COPY services services
COPY configs configs
# editable: the simulator's model files and the default configs stay where the code looks
RUN pip install --no-cache-dir -e .

# the stack's configs are mounted here by compose (configs/ of the checkout, read-only)
ENV ZENOQI_CONFIG_DIR=/etc/zenoqi
EXPOSE 7447
CMD ["python", "-m", "services.cli", "--help"]
