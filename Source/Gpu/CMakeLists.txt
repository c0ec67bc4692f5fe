# Gpu: Vulkan context (own or adopted from a host), function tables, resources, pipelines, uploads, timing.
# Depends on Core only. The Vulkan loader is opened at run time (VulkanLibrary), never linked: VK_NO_PROTOTYPES
# keeps every call going through a Context's function tables.
add_library(lf_gpu STATIC
    VulkanFunctions.hpp VulkanFunctions.cpp
    VulkanLibrary.hpp VulkanLibrary.cpp
    Check.hpp Check.cpp
    Log.hpp
    DeviceSelection.hpp DeviceSelection.cpp
    ValidationMessenger.hpp ValidationMessenger.cpp
    Context.hpp Context.cpp ContextCreate.cpp ContextSubmit.cpp
    Memory.hpp Memory.cpp
    Buffer.hpp Buffer.cpp
    Image.hpp Image.cpp
    Sampler.hpp Sampler.cpp
    Barriers.hpp Barriers.cpp
    UploadRing.hpp UploadRing.cpp
    Descriptors.hpp Descriptors.cpp
    ShaderModule.hpp ShaderModule.cpp
    PipelineHandles.hpp PipelineHandles.cpp
    ComputePipeline.hpp ComputePipeline.cpp
    RenderPass.hpp RenderPass.cpp
    GraphicsPipeline.hpp GraphicsPipeline.cpp
    TimestampQueries.hpp TimestampQueries.cpp
    Transfer.hpp Transfer.cpp
)
add_library(LightField::Gpu ALIAS lf_gpu)
target_link_libraries(lf_gpu PUBLIC lf_core Vulkan::Headers PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(lf_gpu PUBLIC VK_NO_PROTOTYPES)
lf_set_warnings(lf_gpu)
